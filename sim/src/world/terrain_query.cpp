// The TerrainQuery interface's shared parts.
#include "gdl/sim/terrain.hpp"

namespace gdl::sim {

TerrainQuery::~TerrainQuery() = default;

void TerrainQuery::intersect(const Segment* segments, std::size_t n, std::uint32_t mask,
                             SegmentHit* out) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = intersect(segments[i], mask);
}

}  // namespace gdl::sim
