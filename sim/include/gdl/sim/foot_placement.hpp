// Foot placement: where a descending pad meets the ground and how it tilts.
//
// A FootPlacement is a researcher's plug-in point: implement it outside sim/
// and hand it to the simulation. Two come with the library:
//   "1994"      the thesis' algorithm (Goetz 1994, chapter V) exactly;
//   "improved"  a dense pattern and a support-plane fit (sim/README.md).
//
// Who casts: the gait. place() casts only for a probe that is moving down
// and not yet in contact (the thesis' moving-down and ground-contact flags);
// for any other probe it casts nothing and returns nullopt, and the caller
// keeps the foot where it is.
#pragma once

#include "gdl/sim/terrain.hpp"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gdl::sim {

// The thesis' FOOTPAD_RADIUS and LINK4LENGTH (the ankle above the sole), cm.
struct PadGeometry {
    double radius = 22.5;
    double ankle_height = 3.0;
};

struct FootProbe {
    Vec3d sole_center = Vec3d::Zero();  // centre of the pad's sole now, world cm
    double heading_deg = 0;  // the pad's heading about +Y, 0 = +X (sectors are laid out in it)
    bool moving_down = false;
    bool in_contact = false;
    // The caller reads only `contact` (a swing's early contact on its way
    // down to a landing already found): a placement may sample coarser.
    bool contact_only = false;
};

struct PadContact {
    Vec3d sole_center = Vec3d::Zero();  // on the fitted plane, under the probe's centre
    Vec3d normal = Vec3d::UnitY();      // unit, upward (away from the ground)
    bool in_water = false;              // a water surface lies above the sole here
    std::vector<Vec3d> contact_points;  // the points the plane was fitted through
    bool corrected = false;             // the penetration correction changed the plane
    // The sole has reached the ground: the probe's centre is at or below the
    // fitted plane (touch down now, at sole_center). False: ground is seen
    // within reach below; keep descending toward sole_center.
    bool contact = false;
};

class FootPlacement {
public:
    virtual ~FootPlacement();
    virtual std::string name() const = 0;
    // nullopt: no ground within reach this frame (keep descending), or the
    // probe is not one that casts (see above). `cast`, when given, receives
    // the terrain segments cast (for display).
    virtual std::optional<PadContact> place(const TerrainQuery& terrain, const FootProbe& probe,
                                            std::vector<Segment>* cast = nullptr) const = 0;
};

// "1994" or "improved"; throws gdl::Error naming the known ones otherwise.
std::unique_ptr<FootPlacement> make_placement(std::string_view name, const PadGeometry& pad = {});
// The names make_placement knows, in order.
std::vector<std::string> placement_names();

}  // namespace gdl::sim
