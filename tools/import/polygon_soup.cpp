// polygon_soup.cpp — the one way polygons enter a PolygonSoup.
#include "polygon_soup.h"

namespace inkbake {

void PolygonSoup::add_polygon(const uint32_t* positions_idx, const uint32_t* normals_idx,
                              size_t n) {
    // Invariant: corner_normal is empty or has exactly one entry per corner. The first polygon
    // that brings normals back-fills kNoNormal for every corner before it; once it is in use,
    // polygons without normals pad it. A soup whose files give no normals never pays for it.
    if (normals_idx != nullptr && corner_normal.empty()) {
        corner_normal.assign(corner_position.size(), kNoNormal);
    }
    corner_position.insert(corner_position.end(), positions_idx, positions_idx + n);
    if (normals_idx != nullptr) {
        corner_normal.insert(corner_normal.end(), normals_idx, normals_idx + n);
    } else if (!corner_normal.empty()) {
        corner_normal.insert(corner_normal.end(), n, kNoNormal);
    }
    // Importers keep the corner count below 2^32 (they check before adding), so this fits.
    face_offsets.push_back(static_cast<uint32_t>(corner_position.size()));
}

}  // namespace inkbake
