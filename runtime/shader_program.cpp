#include "shader_program.h"

#include <string>
#include <vector>

#include "embedded_files.h"
#include "inkfin/failure.h"

namespace inkfin {

namespace {

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    return log.c_str();
}

std::string program_log(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
    return log.c_str();
}

}  // namespace

GlProgram build_program(const std::vector<ShaderStage>& stages) {
    GlProgram program(glCreateProgram());
    std::vector<GlShader> shaders;
    std::string names;
    for (const ShaderStage& stage : stages) {
        const EmbeddedFile& source = embedded_file(stage.name);
        GlShader shader(glCreateShader(stage.type));
        const GLchar* text = reinterpret_cast<const GLchar*>(source.data);
        const GLint length = GLint(source.size);
        glShaderSource(shader.get(), 1, &text, &length);
        glCompileShader(shader.get());
        GLint ok = GL_FALSE;
        glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
        if (!ok)
            throw InternalError(std::string("shader ") + stage.name + " does not compile: " +
                                shader_log(shader.get()));
        glAttachShader(program.get(), shader.get());
        names += names.empty() ? stage.name : std::string(" + ") + stage.name;
        shaders.push_back(std::move(shader));
    }
    glLinkProgram(program.get());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (!ok) throw InternalError("program " + names + " does not link: " + program_log(program.get()));
    for (const GlShader& shader : shaders) glDetachShader(program.get(), shader.get());
    return program;
}

}  // namespace inkfin
