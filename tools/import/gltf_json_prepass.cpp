// gltf_json_prepass.cpp — nesting limit, version and extension checks, and the rewrite.
#include "gltf_json_prepass.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "file_bytes.h"

namespace inkbake {
namespace gltf {
namespace {

using Json = nlohmann::json;

// Counts brackets outside strings: cheap, and it runs before any parser builds a tree.
ImportError check_nesting(const char* text, size_t size) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (size_t i = 0; i < size; ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) {
                return invalid_input("JSON nests deeper than " + std::to_string(kMaxJsonDepth) +
                                     " levels (at byte " + std::to_string(i) + ")");
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return {};
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; the rest is for people.
std::string parse_error_text(const std::exception& e) {
    std::string text = e.what();
    const size_t tag_end = text.find("] ");
    if (text.rfind("[json.exception.", 0) == 0 && tag_end != std::string::npos) {
        text.erase(0, tag_end + 2);
    }
    return text;
}

ImportError check_version(const Json& root) {
    auto asset = root.find("asset");
    if (asset == root.end() || !asset->is_object()) {
        return invalid_input("no \"asset\" object: not a glTF 2.0 file");
    }
    auto version = asset->find("version");
    if (version == asset->end() || !version->is_string()) {
        return invalid_input("no asset.version: not a glTF 2.0 file");
    }
    const std::string& text = version->get_ref<const std::string&>();
    if (text.rfind("2.", 0) != 0) {
        return invalid_input("glTF version \"" + text + "\" is not supported (2.0 only)");
    }
    return {};
}

bool starts_with(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

// Required extensions that do not touch positions, normals or connectivity can be ignored
// safely; any other we do not implement would leave us baking the wrong shape.
bool extension_is_readable(const std::string& name) {
    if (name == "KHR_draco_mesh_compression" || name == "KHR_mesh_quantization") return true;
    for (const char* appearance : {"KHR_materials_", "KHR_texture_", "EXT_texture_",
                                   "MSFT_texture_", "KHR_lights_", "EXT_lights_"}) {
        if (starts_with(name, appearance)) return true;
    }
    for (const char* metadata : {"KHR_xmp", "KHR_xmp_json_ld", "EXT_mesh_features",
                                 "EXT_structural_metadata", "KHR_animation_pointer"}) {
        if (name == metadata) return true;
    }
    return false;
}

ImportError check_required_extensions(const Json& root) {
    auto required = root.find("extensionsRequired");
    if (required == root.end() || !required->is_array()) return {};
    for (const Json& name : *required) {
        if (name.is_string() && !extension_is_readable(name.get_ref<const std::string&>())) {
            return invalid_input("the file requires extension " + name.get<std::string>() +
                                 ", which inkbake cannot read");
        }
    }
    return {};
}

bool has_nonempty_array(const Json& object, const char* key) {
    auto it = object.find(key);
    return it != object.end() && it->is_array() && !it->empty();
}

// Calls visit(primitive) for every primitive object of every mesh.
template <typename Visit>
void for_each_primitive(Json& root, Visit visit) {
    auto meshes = root.find("meshes");
    if (meshes == root.end() || !meshes->is_array()) return;
    for (Json& mesh : *meshes) {
        if (!mesh.is_object()) continue;
        auto primitives = mesh.find("primitives");
        if (primitives == mesh.end() || !primitives->is_array()) continue;
        for (Json& primitive : *primitives) {
            if (primitive.is_object()) visit(primitive);
        }
    }
}

void note_ignored_features(Json& root, std::vector<std::string>& warnings) {
    // Skins, morph targets and animations are kept (gltf_rig.h): nothing to say about them.
    std::string appearance;
    auto add = [&](const char* what) {
        appearance += (appearance.empty() ? "" : ", ") + std::string(what);
    };
    if (has_nonempty_array(root, "materials")) add("materials");
    if (has_nonempty_array(root, "textures") || has_nonempty_array(root, "images")) add("textures");
    if (has_nonempty_array(root, "cameras")) add("cameras");
    auto extensions = root.find("extensions");
    if (extensions != root.end() && extensions->is_object() &&
        extensions->contains("KHR_lights_punctual")) {
        add("lights");
    }
    if (!appearance.empty()) warnings.push_back(appearance + " ignored: only geometry is baked");

    auto used = root.find("extensionsUsed");
    if (used != root.end() && used->is_array() &&
        std::find(used->begin(), used->end(), Json("EXT_mesh_gpu_instancing")) != used->end()) {
        warnings.push_back("EXT_mesh_gpu_instancing ignored: each mesh baked once, at its node");
    }
}

void remove_ignored_features(Json& root) {
    for (const char* key :
         {"images", "textures", "samplers", "materials", "cameras"}) {
        root.erase(key);
    }
    auto extensions = root.find("extensions");
    if (extensions != root.end() && extensions->is_object()) {
        extensions->erase("KHR_lights_punctual");
    }
    // "samplers" here are the textures'; an animation's samplers live inside it and stay.
}

bool is_integer(const Json& object, const char* key) {
    auto it = object.find(key);
    return it != object.end() && it->is_number_integer();
}

// tinygltf refuses a whole file for one malformed skin or animation, which the bake could lose
// with a warning instead. An animation without its required fields is removed (nothing refers
// to animations by index); a malformed skin removes every skin and the nodes' references to
// them (skins are referred to by index), leaving the meshes placed by their nodes.
void drop_malformed_animation(Json& root, std::vector<std::string>& warnings) {
    auto skins = root.find("skins");
    if (skins != root.end()) {
        bool malformed = !skins->is_array();
        for (size_t i = 0; !malformed && i < skins->size(); ++i) {
            const Json& skin = (*skins)[i];
            malformed = !skin.is_object() || !skin.contains("joints") || !skin["joints"].is_array() || skin["joints"].empty();
            for (size_t j = 0; !malformed && j < skin["joints"].size(); ++j) malformed = !skin["joints"][j].is_number_integer();
            if (malformed) warnings.push_back("skins dropped: skin " + std::to_string(i) + " has no list of joints");
        }
        if (malformed) {
            root.erase("skins");
            auto nodes = root.find("nodes");
            if (nodes != root.end() && nodes->is_array())
                for (Json& node : *nodes)
                    if (node.is_object()) node.erase("skin");
        }
    }
    auto animations = root.find("animations");
    if (animations == root.end()) return;
    if (!animations->is_array()) {
        warnings.push_back("animations dropped: \"animations\" is not an array");
        root.erase("animations");
        return;
    }
    Json kept = Json::array();
    for (size_t a = 0; a < animations->size(); ++a) {
        const Json& anim = (*animations)[a];
        bool ok = anim.is_object() && anim.contains("channels") && anim["channels"].is_array() && anim.contains("samplers") &&
                  anim["samplers"].is_array();
        for (size_t c = 0; ok && c < anim["channels"].size(); ++c) {
            const Json& ch = anim["channels"][c];
            ok = ch.is_object() && is_integer(ch, "sampler") && ch.contains("target") && ch["target"].is_object() &&
                 ch["target"].contains("path") && ch["target"]["path"].is_string();
        }
        for (size_t s = 0; ok && s < anim["samplers"].size(); ++s) {
            const Json& sm = anim["samplers"][s];
            ok = sm.is_object() && is_integer(sm, "input") && is_integer(sm, "output");
        }
        if (ok) kept.push_back(anim);
        else warnings.push_back("animation " + std::to_string(a) + " dropped: its channels or samplers lack required fields");
    }
    // Nothing refers to an animation by index; an unnamed one kept is named by its new place.
    (*animations) = std::move(kept);
}

// The indices of a Draco primitive live in the Draco stream; the accessor that stands for them
// has no bufferView, which tinygltf 2.7 (built without Draco) rejects.
void drop_draco_index_accessors(Json& root) {
    for_each_primitive(root, [](Json& primitive) {
        auto extensions = primitive.find("extensions");
        if (extensions != primitive.end() && extensions->is_object() &&
            extensions->contains("KHR_draco_mesh_compression")) {
            primitive.erase("indices");
        }
    });
}

}  // namespace

ImportError prepare_json(const char* json, size_t size, std::string& prepared,
                         std::vector<std::string>& warnings) {
    if (ImportError error = check_nesting(json, size)) return error;
    Json root;
    try {
        root = Json::parse(json, json + size);
    } catch (const Json::exception& e) {
        return invalid_input("invalid JSON: " + parse_error_text(e));
    }
    if (!root.is_object()) return invalid_input("the JSON is not an object: not a glTF file");
    if (ImportError error = check_version(root)) return error;
    if (ImportError error = check_required_extensions(root)) return error;

    note_ignored_features(root, warnings);
    remove_ignored_features(root);
    drop_malformed_animation(root, warnings);
    drop_draco_index_accessors(root);
    prepared = root.dump(-1, ' ', false, Json::error_handler_t::replace);
    return {};
}

}  // namespace gltf
}  // namespace inkbake
