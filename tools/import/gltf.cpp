// gltf.cpp — the glTF 2.0 importer (.gltf and .glb, external and embedded buffers, Draco):
// the default scene's meshes, each in world space, as triangles.
//
// The stages, one file each:
//   gltf_container     .gltf or .glb; GLB chunks checked
//   gltf_json_prepass  nesting limit, version, required extensions; the JSON rewritten for
//                      tinygltf (ignored sections out, Draco index accessors out)
//   gltf_load          tinygltf, reading buffer files only next to the .gltf
//   gltf_scene         node graph checks, default scene, world transforms
//   gltf_primitive     modes to triangles, through gltf_accessor (checked reads) or gltf_draco
//   gltf_geometry      world-space placement into the soup
//   gltf_rig           skins, nodes, morph targets and clips (format 1.4's rig), and each
//                      instance posed at rest into the soup with its animation data
//                      (gltf_posed), for a file that has any of them
// Everything that can fail on bad data runs before the soup is touched.
#include <memory>
#include <new>
#include <utility>

#include "file_bytes.h"
#include "gltf_buffer_files.h"
#include "gltf_container.h"
#include "gltf_geometry.h"
#include "gltf_json_prepass.h"
#include "gltf_load.h"
#include "gltf_primitive.h"
#include "gltf_rig.h"
#include "gltf_scene.h"
#include "importers.h"
#include "soup_animation.h"

namespace inkbake {
namespace {

// The decoded meshes the scene shows, with where it shows them.
struct DecodedScene {
    std::vector<gltf::MeshInstance> instances;
    std::vector<gltf::MeshGeometry> meshes;  // indexed like the file's meshes
    // With skins, morph targets or clips: the rig and how each instance is bound to it.
    std::shared_ptr<SoupAnimation> rig;
    std::vector<gltf::InstanceBinding> bindings;
};

ImportError decode_scene(const std::string& path, DecodedScene& scene,
                         std::vector<std::string>& warnings) {
    tinygltf::Model model;
    {
        std::string bytes;
        if (ImportError error = read_file_bytes(path, bytes)) return error;
        gltf::Container container;
        if (ImportError error = gltf::split_container(bytes, container, warnings)) return error;
        std::string json;
        ImportError error = gltf::prepare_json(container.json, container.json_size, json, warnings);
        if (error) return error;
        error = gltf::load_model(json, container, gltf::folder_of(path), model, warnings);
        if (error) return error;
    }  // the file's bytes are no longer needed: tinygltf copied the buffers

    if (ImportError error = gltf::collect_mesh_instances(model, scene.instances, warnings)) {
        return error;
    }
    const bool animated = gltf::has_animation(model, scene.instances);
    scene.meshes.resize(model.meshes.size());
    std::vector<bool> decoded(model.meshes.size(), false);
    gltf::SkippedModes skipped;
    for (const gltf::MeshInstance& instance : scene.instances) {
        const size_t mesh = size_t(instance.mesh);
        if (decoded[mesh]) continue;
        decoded[mesh] = true;
        ImportError error =
            gltf::decode_mesh(model, instance.mesh, animated, scene.meshes[mesh], skipped, warnings);
        if (error) return error;
    }
    skipped.describe(warnings);
    if (animated) {
        scene.rig = std::make_shared<SoupAnimation>();
        if (ImportError error = gltf::build_rig(model, scene.instances, scene.meshes, *scene.rig, scene.bindings, warnings))
            return error;
    }
    return {};
}

ImportError import_into(const std::string& path, PolygonSoup& out) {
    std::vector<std::string> warnings;
    DecodedScene scene;
    if (ImportError error = decode_scene(path, scene, warnings)) return error;

    gltf::SoupGrowth growth;
    for (const gltf::MeshInstance& instance : scene.instances) {
        growth.add(scene.meshes[size_t(instance.mesh)]);
    }
    if (ImportError error = gltf::check_fits(out, growth)) return error;
    gltf::reserve(out, growth);
    if (scene.rig && out.positions.empty()) {
        // The soup's positions are then the rest pose, each with its animation data.
        for (size_t i = 0; i < scene.instances.size(); ++i) {
            const int mesh = scene.instances[i].mesh;
            if (ImportError error = gltf::append_posed_instance(scene.meshes[size_t(mesh)], scene.bindings[i], mesh,
                                                                *scene.rig, out))
                return error;
        }
        out.animation = std::move(scene.rig);
    } else {
        if (scene.rig) warnings.push_back("animation dropped: the soup already holds another file's positions");
        for (const gltf::MeshInstance& instance : scene.instances) {
            gltf::append_instance(scene.meshes[size_t(instance.mesh)], instance.world, out);
        }
    }
    for (std::string& warning : warnings) out.warnings.push_back(std::move(warning));
    return {};
}

// The sizes of a soup's arrays, to put it back as it was after a failure.
struct SoupSizes {
    explicit SoupSizes(const PolygonSoup& soup)
        : positions(soup.positions.size()),
          normals(soup.normals.size()),
          face_offsets(soup.face_offsets.size()),
          corner_position(soup.corner_position.size()),
          corner_normal(soup.corner_normal.size()),
          warnings(soup.warnings.size()) {}
    // Shrinking never allocates, so this cannot fail even after std::bad_alloc.
    void restore(PolygonSoup& soup) const {
        soup.positions.resize(positions);
        soup.normals.resize(normals);
        soup.face_offsets.resize(face_offsets);
        soup.corner_position.resize(corner_position);
        soup.corner_normal.resize(corner_normal);
        soup.warnings.resize(warnings);
    }
    size_t positions, normals, face_offsets, corner_position, corner_normal, warnings;
};

}  // namespace

// The same frame as import_file() in file_bytes.h (exceptions become errors, a failure leaves
// `out` as it was), which cannot be used here: it hands the parser bytes without the path,
// and external buffers are found relative to the .gltf.
ImportError import_gltf(const std::string& path, PolygonSoup& out) {
    const SoupSizes before(out);
    ImportError error;
    try {
        error = import_into(path, out);
    } catch (const std::bad_alloc&) {
        error = ImportError{ImportError::io, "out of memory"};
    } catch (const std::exception& e) {
        error = invalid_input(std::string("unexpected failure: ") + e.what());
    } catch (...) {
        error = invalid_input("unexpected failure");
    }
    if (error) {
        before.restore(out);
        out.animation.reset();  // only an animated import sets it, and only on success
    }
    return error;
}

}  // namespace inkbake
