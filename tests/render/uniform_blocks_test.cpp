// The uniform blocks as the GL linked them against the C++ structs that fill them
// (runtime/uniform_blocks.h): for every program the renderer builds, each active block's binding
// point and size and each member's offset, type and size, asked of the linked program
// (glGetProgramResourceiv), must be what the C++ side writes, and nothing but samplers and
// images may be left outside a block. The GLSL (shaders/*_block.glsl) and the C++ are written
// separately; this is the check that they agree, by a third party: the GL's own std140 layout.
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "embedded_files.h"
#include "in_process.h"
#include "shader_program.h"
#include "uniform_blocks.h"

namespace inkfin_test {
namespace {

struct Member {
    std::string name;  // as the GL names a member of a block with an instance name: Block.member
    size_t offset;
    size_t size;
};

struct BlockLayout {
    std::string name;
    uint32_t binding;
    size_t size;
    std::vector<Member> members;
};

// The C++ side of one member: its GL name, offsetof and sizeof.
#define INKFIN_MEMBER(Block, member) \
    Member { #Block "." #member, offsetof(inkfin::Block, member), sizeof(inkfin::Block::member) }
#define INKFIN_BLOCK(Block, ...) \
    BlockLayout { #Block, inkfin::Block::kBinding, sizeof(inkfin::Block), {__VA_ARGS__} }

const std::map<std::string, BlockLayout>& cpp_blocks() {
    static const std::map<std::string, BlockLayout> blocks = [] {
        const BlockLayout all[] = {
            INKFIN_BLOCK(FrameBlock, INKFIN_MEMBER(FrameBlock, view_projection), INKFIN_MEMBER(FrameBlock, eye),
                         INKFIN_MEMBER(FrameBlock, ortho), INKFIN_MEMBER(FrameBlock, toward_viewer),
                         INKFIN_MEMBER(FrameBlock, alpha), INKFIN_MEMBER(FrameBlock, light_world),
                         INKFIN_MEMBER(FrameBlock, ragged_amount), INKFIN_MEMBER(FrameBlock, camera_right),
                         INKFIN_MEMBER(FrameBlock, ragged_frequency), INKFIN_MEMBER(FrameBlock, ink),
                         INKFIN_MEMBER(FrameBlock, soft_edges), INKFIN_MEMBER(FrameBlock, viewport)),
            INKFIN_BLOCK(FillBlock, INKFIN_MEMBER(FillBlock, two_sided)),
            INKFIN_BLOCK(HatchBlock, INKFIN_MEMBER(HatchBlock, two_sided), INKFIN_MEMBER(HatchBlock, band),
                         INKFIN_MEMBER(HatchBlock, frequency)),
            INKFIN_BLOCK(FinBlock, INKFIN_MEMBER(FinBlock, half_width), INKFIN_MEMBER(FinBlock, crease_cos),
                         INKFIN_MEMBER(FinBlock, depth_bias), INKFIN_MEMBER(FinBlock, stroke_period),
                         INKFIN_MEMBER(FinBlock, two_sided), INKFIN_MEMBER(FinBlock, crease_rule),
                         INKFIN_MEMBER(FinBlock, first_edge), INKFIN_MEMBER(FinBlock, edge_count),
                         INKFIN_MEMBER(FinBlock, drop_facing), INKFIN_MEMBER(FinBlock, simplify),
                         INKFIN_MEMBER(FinBlock, simplify_levels), INKFIN_MEMBER(FinBlock, evo_from_edges)),
            INKFIN_BLOCK(PaperExpandBlock, INKFIN_MEMBER(PaperExpandBlock, first_edge),
                         INKFIN_MEMBER(PaperExpandBlock, edge_count)),
            INKFIN_BLOCK(ContourBlock, INKFIN_MEMBER(ContourBlock, param_center),
                         INKFIN_MEMBER(ContourBlock, triangle_count), INKFIN_MEMBER(ContourBlock, param_axis_x),
                         INKFIN_MEMBER(ContourBlock, pieces), INKFIN_MEMBER(ContourBlock, param_axis_y),
                         INKFIN_MEMBER(ContourBlock, has_boundary), INKFIN_MEMBER(ContourBlock, kind),
                         INKFIN_MEMBER(ContourBlock, vertex_count), INKFIN_MEMBER(ContourBlock, capacity),
                         INKFIN_MEMBER(ContourBlock, half_width), INKFIN_MEMBER(ContourBlock, depth_bias),
                         INKFIN_MEMBER(ContourBlock, param_scale), INKFIN_MEMBER(ContourBlock, stroke_period),
                         INKFIN_MEMBER(ContourBlock, taper), INKFIN_MEMBER(ContourBlock, taper_period)),
            INKFIN_BLOCK(MarksBlock, INKFIN_MEMBER(MarksBlock, size_px), INKFIN_MEMBER(MarksBlock, depth_bias),
                         INKFIN_MEMBER(MarksBlock, band), INKFIN_MEMBER(MarksBlock, curvature),
                         INKFIN_MEMBER(MarksBlock, radius), INKFIN_MEMBER(MarksBlock, area_per_seed)),
            INKFIN_BLOCK(BlendBlock, INKFIN_MEMBER(BlendBlock, vertex_count), INKFIN_MEMBER(BlendBlock, simplify),
                         INKFIN_MEMBER(BlendBlock, simplify_levels)),
            INKFIN_BLOCK(PoseBlock, INKFIN_MEMBER(PoseBlock, vertex_count), INKFIN_MEMBER(PoseBlock, welded_count),
                         INKFIN_MEMBER(PoseBlock, influences), INKFIN_MEMBER(PoseBlock, target_count),
                         INKFIN_MEMBER(PoseBlock, render), INKFIN_MEMBER(PoseBlock, edge_count),
                         INKFIN_MEMBER(PoseBlock, has_field)),
            INKFIN_BLOCK(OutlineSegmentsBlock, INKFIN_MEMBER(OutlineSegmentsBlock, capacity),
                         INKFIN_MEMBER(OutlineSegmentsBlock, key_stride), INKFIN_MEMBER(OutlineSegmentsBlock, phase)),
            INKFIN_BLOCK(ChainBlock, INKFIN_MEMBER(ChainBlock, viewport_origin), INKFIN_MEMBER(ChainBlock, min_stroke),
                         INKFIN_MEMBER(ChainBlock, half_width), INKFIN_MEMBER(ChainBlock, stroke_period),
                         INKFIN_MEMBER(ChainBlock, taper), INKFIN_MEMBER(ChainBlock, taper_period),
                         INKFIN_MEMBER(ChainBlock, depth_tolerance), INKFIN_MEMBER(ChainBlock, capacity),
                         INKFIN_MEMBER(ChainBlock, has_previous), INKFIN_MEMBER(ChainBlock, has_depth),
                         INKFIN_MEMBER(ChainBlock, end_taper_px), INKFIN_MEMBER(ChainBlock, still),
                         INKFIN_MEMBER(ChainBlock, count_ink)),
        };
        std::map<std::string, BlockLayout> by_name;
        for (const BlockLayout& block : all) by_name.emplace(block.name, block);
        return by_name;
    }();
    return blocks;
}

// Every program the passes build (pass_*.cpp, normal_blend.cpp, coverage_mask.cpp,
// outline_segments.cpp), with the blocks its shaders declare. EveryShaderIsInAProgram below keeps the list complete.
struct ProgramCase {
    std::string name;
    std::vector<inkfin::ShaderStage> stages;
    std::set<std::string> blocks;
};

const std::vector<ProgramCase>& programs() {
    static const std::vector<ProgramCase> list = {
        {"fill", {{GL_VERTEX_SHADER, "fill.vert"}, {GL_FRAGMENT_SHADER, "fill.frag"}}, {"FrameBlock", "FillBlock"}},
        {"hatch", {{GL_VERTEX_SHADER, "hatch.vert"}, {GL_FRAGMENT_SHADER, "hatch.frag"}}, {"FrameBlock", "HatchBlock"}},
        {"fins paper", {{GL_VERTEX_SHADER, "fin_paper.vert"}, {GL_FRAGMENT_SHADER, "fin.frag"}}, {"FrameBlock", "FinBlock"}},
        {"fins pulled", {{GL_VERTEX_SHADER, "fin_pulled.vert"}, {GL_FRAGMENT_SHADER, "fin.frag"}}, {"FrameBlock", "FinBlock"}},
        {"fins geometry",
         {{GL_VERTEX_SHADER, "fin_geometry.vert"}, {GL_GEOMETRY_SHADER, "fin_geometry.geom"}, {GL_FRAGMENT_SHADER, "fin.frag"}},
         {"FrameBlock", "FinBlock"}},
        {"paper expand", {{GL_COMPUTE_SHADER, "paper_expand.comp"}}, {"PaperExpandBlock"}},
        {"contour values", {{GL_COMPUTE_SHADER, "contour_vertex_values.comp"}}, {"FrameBlock", "ContourBlock"}},
        {"contour extract", {{GL_COMPUTE_SHADER, "contour_extract.comp"}}, {"ContourBlock"}},
        {"contour stroke", {{GL_VERTEX_SHADER, "contour_stroke.vert"}, {GL_FRAGMENT_SHADER, "contour_stroke.frag"}},
         {"FrameBlock", "ContourBlock"}},
        {"marks", {{GL_VERTEX_SHADER, "marks.vert"}, {GL_FRAGMENT_SHADER, "marks.frag"}}, {"FrameBlock", "MarksBlock"}},
        {"blend normals", {{GL_COMPUTE_SHADER, "blend_normals.comp"}}, {"BlendBlock"}},
        {"pose vertices", {{GL_COMPUTE_SHADER, "pose_vertices.comp"}}, {"PoseBlock"}},
        {"pose evos", {{GL_COMPUTE_SHADER, "pose_evos.comp"}}, {"PoseBlock"}},
        {"coverage", {{GL_VERTEX_SHADER, "coverage.vert"}, {GL_FRAGMENT_SHADER, "coverage.frag"}}, {"FrameBlock"}},
        {"outline extract", {{GL_COMPUTE_SHADER, "outline_extract.comp"}},
         {"FrameBlock", "FinBlock", "OutlineSegmentsBlock"}},
        {"outline link", {{GL_COMPUTE_SHADER, "outline_link.comp"}}, {"FrameBlock", "OutlineSegmentsBlock"}},
        {"contour link", {{GL_COMPUTE_SHADER, "contour_link.comp"}}, {"ContourBlock"}},
        {"chain args", {{GL_COMPUTE_SHADER, "chain_args.comp"}}, {"ChainBlock"}},
        {"chain nodes", {{GL_COMPUTE_SHADER, "chain_nodes.comp"}}, {"FrameBlock", "ChainBlock"}},
        {"chain rank", {{GL_COMPUTE_SHADER, "chain_rank.comp"}}, {"ChainBlock"}},
        {"chain length", {{GL_COMPUTE_SHADER, "chain_length.comp"}}, {"ChainBlock"}},
        {"chain vote", {{GL_COMPUTE_SHADER, "chain_vote.comp"}}, {"ChainBlock"}},
        {"chain support", {{GL_COMPUTE_SHADER, "chain_support.comp"}}, {"ChainBlock"}},
        {"chain final", {{GL_COMPUTE_SHADER, "chain_final.comp"}}, {"ChainBlock"}},
        {"chain joints", {{GL_COMPUTE_SHADER, "chain_joints.comp"}}, {"ChainBlock"}},
        {"chain stroke", {{GL_VERTEX_SHADER, "chain_stroke.vert"}, {GL_FRAGMENT_SHADER, "chain_stroke.frag"}},
         {"FrameBlock", "ChainBlock"}},
        {"chain ids", {{GL_VERTEX_SHADER, "chain_ids.vert"}, {GL_FRAGMENT_SHADER, "chain_ids.frag"}},
         {"FrameBlock", "ChainBlock"}},
    };
    return list;
}

std::string resource_name(GLuint program, GLenum interface, GLuint index) {
    GLint length = 0;
    const GLenum property = GL_NAME_LENGTH;
    glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &length);
    std::string name(size_t(length > 0 ? length : 1), '\0');
    glGetProgramResourceName(program, interface, index, GLsizei(name.size()), nullptr, name.data());
    return name.c_str();
}

GLint resource_int(GLuint program, GLenum interface, GLuint index, GLenum property) {
    GLint value = -1;
    glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &value);
    return value;
}

// Bytes of the one-element types the blocks use; 0 for anything else (which the test refuses).
size_t type_bytes(GLenum type) {
    switch (type) {
    case GL_FLOAT: case GL_INT: case GL_UNSIGNED_INT: return 4;
    case GL_FLOAT_VEC2: return 8;
    case GL_FLOAT_VEC3: return 12;
    case GL_FLOAT_VEC4: return 16;
    case GL_FLOAT_MAT4: return 64;
    default: return 0;
    }
}

// What may stay a loose uniform: opaque types, bound to texture or image units.
bool is_sampler_or_image(GLenum type) {
    switch (type) {
    case GL_SAMPLER_1D: case GL_SAMPLER_2D: case GL_SAMPLER_3D: case GL_SAMPLER_CUBE:
    case GL_SAMPLER_2D_SHADOW: case GL_SAMPLER_2D_ARRAY: case GL_SAMPLER_2D_MULTISAMPLE: case GL_SAMPLER_BUFFER:
    case GL_INT_SAMPLER_2D: case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_IMAGE_1D: case GL_IMAGE_2D: case GL_IMAGE_3D: case GL_IMAGE_BUFFER: case GL_IMAGE_2D_ARRAY:
    case GL_INT_IMAGE_2D: case GL_UNSIGNED_INT_IMAGE_2D: case GL_UNSIGNED_INT_IMAGE_BUFFER:
        return true;
    default:
        return false;
    }
}

TEST(UniformBlocks, EveryProgramsBlocksMatchTheCppStructs) {
    make_test_context_current();
    for (const ProgramCase& c : programs()) {
        SCOPED_TRACE(c.name);
        inkfin::GlProgram linked = inkfin::build_program(c.stages);
        const GLuint program = linked.get();

        GLint block_count = 0;
        glGetProgramInterfaceiv(program, GL_UNIFORM_BLOCK, GL_ACTIVE_RESOURCES, &block_count);
        std::set<std::string> seen;
        for (GLuint b = 0; b < GLuint(block_count); ++b) {
            const std::string name = resource_name(program, GL_UNIFORM_BLOCK, b);
            SCOPED_TRACE(name);
            seen.insert(name);
            const auto known = cpp_blocks().find(name);
            ASSERT_NE(known, cpp_blocks().end()) << "a block no C++ struct mirrors";
            const BlockLayout& cpp = known->second;
            // Looked up by name as the passes never do: the index must agree with the enumeration.
            EXPECT_EQ(glGetProgramResourceIndex(program, GL_UNIFORM_BLOCK, name.c_str()), b);
            EXPECT_EQ(resource_int(program, GL_UNIFORM_BLOCK, b, GL_BUFFER_BINDING), GLint(cpp.binding));
            EXPECT_EQ(resource_int(program, GL_UNIFORM_BLOCK, b, GL_BUFFER_DATA_SIZE), GLint(cpp.size));

            const GLint member_count = resource_int(program, GL_UNIFORM_BLOCK, b, GL_NUM_ACTIVE_VARIABLES);
            ASSERT_EQ(member_count, GLint(cpp.members.size())) << "the GLSL and C++ blocks have different members";
            std::vector<GLint> members(static_cast<size_t>(member_count));
            const GLenum active = GL_ACTIVE_VARIABLES;
            glGetProgramResourceiv(program, GL_UNIFORM_BLOCK, b, 1, &active, member_count, nullptr, members.data());
            std::map<std::string, GLuint> gl_members;
            for (GLint m : members) gl_members.emplace(resource_name(program, GL_UNIFORM, GLuint(m)), GLuint(m));
            for (const Member& member : cpp.members) {
                SCOPED_TRACE(member.name);
                const auto found = gl_members.find(member.name);
                ASSERT_NE(found, gl_members.end()) << "the GLSL block has no such member";
                const GLuint u = found->second;
                EXPECT_EQ(resource_int(program, GL_UNIFORM, u, GL_OFFSET), GLint(member.offset));
                const GLenum type = GLenum(resource_int(program, GL_UNIFORM, u, GL_TYPE));
                EXPECT_NE(type_bytes(type), 0u) << "a type the blocks do not use: 0x" << std::hex << type;
                EXPECT_EQ(type_bytes(type), member.size);
                EXPECT_EQ(resource_int(program, GL_UNIFORM, u, GL_ARRAY_SIZE), 1);
                if (type == GL_FLOAT_MAT4) {  // glm's matrices: columns of 16 bytes, column-major
                    EXPECT_EQ(resource_int(program, GL_UNIFORM, u, GL_MATRIX_STRIDE), 16);
                    EXPECT_EQ(resource_int(program, GL_UNIFORM, u, GL_IS_ROW_MAJOR), 0);
                }
            }
        }
        EXPECT_EQ(seen, c.blocks);

        GLint uniform_count = 0;
        glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &uniform_count);
        for (GLuint u = 0; u < GLuint(uniform_count); ++u) {
            if (resource_int(program, GL_UNIFORM, u, GL_BLOCK_INDEX) != -1) continue;
            EXPECT_TRUE(is_sampler_or_image(GLenum(resource_int(program, GL_UNIFORM, u, GL_TYPE))))
                << resource_name(program, GL_UNIFORM, u) << " is a uniform outside a block";
        }
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(UniformBlocks, EveryShaderIsInAProgram) {
    std::set<std::string> tested;
    for (const ProgramCase& c : programs())
        for (const inkfin::ShaderStage& stage : c.stages) tested.insert(stage.name);
    for (size_t i = 0; i < inkfin::kEmbeddedFileCount; ++i) {
        const std::string name = inkfin::kEmbeddedFiles[i].name;
        const std::string ext = name.substr(name.find_last_of('.') + 1);
        if (ext == "vert" || ext == "frag" || ext == "geom" || ext == "comp") {
            EXPECT_TRUE(tested.count(name)) << name << " is in no program the layout test links";
        }
    }
}

TEST(UniformBlocks, EachBlockHasItsOwnBindingPoint) {
    std::set<uint32_t> bindings;
    for (const auto& [name, block] : cpp_blocks())
        EXPECT_TRUE(bindings.insert(block.binding).second) << name << " shares binding " << block.binding;
}

}  // namespace
}  // namespace inkfin_test
