// independent_gltf_pose.h — a glTF 2.0 pose worked out from the file alone, for checking
// `emesh export --time` against: its own JSON/GLB/accessor reading and its own glTF 2.0 math
// (node T·R·S or matrix, STEP / LINEAR with slerp / CUBICSPLINE samplers clamped outside their
// keys, joint global × inverse bind, linear blend skinning with weights divided by their sum,
// morph targets), in double. It shares no code with inkfin's importer, bake or evaluator, so a
// mistake there cannot hide in both.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pose_check {

using Vec3 = std::array<double, 3>;

class GltfPose {
public:
    // Reads a .gltf (buffers as files beside it or data: URIs) or a .glb; throws
    // std::runtime_error naming what it cannot read.
    explicit GltfPose(const std::string& path);

    size_t clip_count() const;
    // Every key time of the clip's samplers, sorted, each once.
    std::vector<double> key_times(size_t clip) const;

    // Every vertex of every triangle primitive of the default scene's mesh nodes, in source order
    // (nodes depth first, children in order; primitives in order; vertices by index), posed at
    // `seconds` of `clip`, or at rest (every node at its rest transform, default weights) when
    // clip < 0.
    std::vector<Vec3> pose(int clip, double seconds) const;

private:
    nlohmann::json doc_;
    std::vector<std::string> buffers_;
    // The values of an accessor as doubles, `components` per element (normalized integers mapped
    // to [0,1] / [-1,1], other integers as they are).
    std::vector<double> read_accessor(int index, size_t& components) const;
};

}  // namespace pose_check
