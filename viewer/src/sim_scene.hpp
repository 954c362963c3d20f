// What aquasim's window shows: the world and the robot built once, the robot
// posed from the Simulation every frame, the feet's probes and contacts, the
// HUD. The window (sim_window.cpp) and --screenshot both drive it.
#pragma once

#include "gdl/viewer/assembly_graph.hpp"
#include "gdl/viewer/converted_assembly.hpp"
#include "gdl/viewer/lod_forcing.hpp"
#include "gdl/viewer/overlays.hpp"
#include "gdl/viewer/render.hpp"
#include "gdl/viewer/sim_window.hpp"

#include <osg/Camera>
#include <osg/Fog>
#include <osg/Geometry>

#include <array>
#include <memory>

namespace gdl::viewer {

class SimScene {
public:
    // Throws ParseError / gdl::Error for a bad world, assembly or setting.
    explicit SimScene(const SimWindowSettings& settings);

    osg::Group* root() const { return root_.get(); }
    Hud& hud() { return hud_; }
    // The window's camera: its clear colour follows the fog; its view's
    // frame stamp tells which frames the draw thread may still be drawing.
    void set_camera(osg::Camera* camera);

    // Steps the simulation until it has caught up with `seconds` of real
    // time since the first call (at most a quarter second of steps per
    // call), then poses the robot.
    void advance_to(double seconds);
    // Steps `seconds` of simulated time at once (for --screenshot).
    void run_for(double seconds);

    // The robot's graph: the assembly's parts, or its conversion (--robot).
    osg::Node* robot_root() const;
    osg::Vec3d body_position() const;
    ViewPoint follow_view() const;
    osg::Vec4 clear_color() const;
    std::string status_line() const;

    bool fog() const { return fog_on_; }
    void set_fog(bool on);
    bool show_feet() const { return feet_on_; }
    void set_show_feet(bool on);
    void toggle_stats();
    void toggle_help();
    void toggle_texturing();
    bool back_face_culling() const { return culling_on_; }
    void set_back_face_culling(bool on);
    // The robot's level of detail: -1 automatic, k level k (aquasim --lod).
    std::string set_lod(int level) { return lods_.set(level); }
    std::string next_lod() { return lods_.next(); }
    void change_speed(double delta);
    void change_turn(double delta_deg_per_s);
    void next_gait();
    void next_placement();
    void reset();
    void move_boom(int joint, double delta_deg);  // 0 base, 1 link 1, 2 link 2

private:
    void update();
    void update_feet();
    osg::Vec3 local(const Vec3d& p) const;  // a world position, from origin_
    void apply_clear();

    std::unique_ptr<sim::Simulation> sim_;
    std::unique_ptr<AssemblyGraph> robot_;                // drawn from the assembly's parts
    std::unique_ptr<ConvertedAssembly> converted_robot_;  // or from its conversion
    sim::RunFollower* follower_ = nullptr;
    std::unique_ptr<AssemblyGraph> followed_;  // the follower's robot (its pose()), translucent
    void step();                               // the simulation, then the follower
    osg::ref_ptr<osg::Group> root_, world_;
    osg::ref_ptr<osg::Node> lit_;  // the world and the robots, under the light
    Hud hud_;
    DrawnFrames drawn_;  // the root's and lit_'s StateSets, changed by keys
    osg::ref_ptr<osg::Fog> fog_;
    osg::ref_ptr<osg::Geometry> segments_, contacts_;
    osg::ref_ptr<osg::Geode> feet_;
    osg::Vec3d origin_;  // the feet's lines are drawn from it: the world's grid point
    osg::Camera* camera_ = nullptr;
    std::array<double, 3> boom_{0, 0, 0};
    FrameRate frame_rate_;
    double start_ = -1, speed_ = 0, turn_ = 0;
    bool fog_on_ = false, feet_on_ = false, stats_on_ = false, textures_on_ = true,
         culling_on_ = false;
    LodForcing lods_;
    FollowCamera follow_;
    ModelStats stats_;
    std::string status_;  // the HUD's status line as last set
    // Collisions: each part's own geometry nodes (by RobotCollisions part),
    // drawn in the warning colour while the part is in contact; the last
    // pair seen in contact, for the HUD.
    void find_part_geometry();
    void update_collisions();
    struct Drawn {
        osg::ref_ptr<osg::Node> node;
        osg::ref_ptr<osg::StateSet> own;  // its StateSet when not warned
    };
    std::vector<std::vector<Drawn>> part_geometry_;
    std::vector<bool> warned_;
    osg::ref_ptr<osg::StateSet> warning_;
    std::string last_pair_;

public:
    // Whether part `name` (a RobotCollisions part) is drawn in the warning
    // colour now; the key and screenshot tests ask.
    bool drawn_as_colliding(const std::string& name) const;
};

}  // namespace gdl::viewer
