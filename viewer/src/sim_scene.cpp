#include "sim_scene.hpp"

#include "gdl/imageio.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/viewer/local_origin.hpp"
#include "gdl/viewer/model_loader.hpp"

#include <osg/BlendFunc>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/Point>
#include <osgText/Text>

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>

namespace gdl::viewer {
namespace {

// The water's colour: the underwater look of F3 (fog and background).
const osg::Vec4 kWater(0.05f, 0.2f, 0.26f, 1.f);
const osg::Vec4 kAir(0.18f, 0.2f, 0.24f, 1.f);
const char* const kBoomJoints[3] = {"boom_base", "link1", "link2"};

osg::ref_ptr<osg::Geometry> dynamic_lines(GLenum mode, const osg::Vec4& color) {
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setDataVariance(osg::Object::DYNAMIC);
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    g->setVertexArray(new osg::Vec3Array);
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array(1);
    (*c)[0] = color;
    g->setColorArray(c.get(), osg::Array::BIND_OVERALL);
    g->addPrimitiveSet(new osg::DrawArrays(mode, 0, 0));
    return g;
}

void set_points(osg::Geometry& g, const std::vector<osg::Vec3>& points) {
    auto* v = static_cast<osg::Vec3Array*>(g.getVertexArray());
    v->assign(points.begin(), points.end());
    v->dirty();
    static_cast<osg::DrawArrays*>(g.getPrimitiveSet(0))->setCount(GLsizei(points.size()));
    g.dirtyBound();
}

}  // namespace

SimScene::SimScene(const SimWindowSettings& settings)
    : sim_(std::make_unique<sim::Simulation>(settings.sim)),
      root_(new osg::Group),
      world_(new osg::Group),
      hud_(settings.width, settings.height) {
    follow_ = settings.camera;
    speed_ = settings.sim.speed;
    turn_ = settings.sim.turn_deg_per_s;
    ModelSources sources;
    sources.libraries = settings.sim.world.libraries;
    sources.include_dirs = settings.sim.world.include_dirs;
    for (const auto* list : {&settings.sim.world.terrain, &settings.sim.world.water})
        for (const std::string& f : *list) {
            LoadedModel m = load_model(f, sources);
            stats_ += m.stats;
            // A file in another unit (--world-unit), drawn where it is
            // simulated: in centimetres.
            // A Z-up mesh (--world-up z) turned as the simulation turns it.
            const double k = sim::world_file_scale(f, settings.sim.world.unit);
            const bool z_up = sim::world_file_z_up(f, settings.sim.world.up);
            if (k == 1 && !z_up) {
                world_->addChild(m.node.get());
            } else {
                // OSG's row vectors: scale, then (x, y, z) -> (x, z, -y).
                const osg::Matrixd turn =
                    z_up ? osg::Matrixd(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1)
                         : osg::Matrixd();
                osg::ref_ptr<osg::MatrixTransform> scaled =
                    new osg::MatrixTransform(osg::Matrixd::scale(k, k, k) * turn);
                scaled->getOrCreateStateSet()->setMode(GL_RESCALE_NORMAL, osg::StateAttribute::ON);
                scaled->addChild(m.node.get());
                world_->addChild(scaled.get());
            }
            // Measured terrain in its own coordinates, kilometres out, is
            // drawn from small numbers (local_origin.hpp).
            recentre_far_geometry(*m.node, kLocalGridCm / k);
        }
    {
        const gdl::Box b = sim_->world().bounds();
        const Vec3d c = grid_point((b.min + b.max) / 2, kLocalGridCm);
        origin_ = osg::Vec3d(c.x(), c.y(), c.z());
    }
    AssemblySceneOptions load;
    load.load.images = &osg_image_reader();
    load.load.include_dirs = settings.sim.world.include_dirs;
    if (settings.robot_model.empty()) {
        robot_ = std::make_unique<AssemblyGraph>(sim_->assembly(), sim_->posture(), load);
        stats_ += robot_->graph().stats;
    } else {
        converted_robot_ =
            std::make_unique<ConvertedAssembly>(sim_->assembly(), settings.robot_model);
        stats_ += converted_robot_->stats();
    }

    follower_ = settings.follower;
    if (follower_) {
        follower_->start(*sim_);
        Posture p = sim_->posture();
        if (follower_->pose(p)) {
            followed_ = std::make_unique<AssemblyGraph>(sim_->assembly(), p, load);
            // One translucent colour over every part, drawn after the opaque
            // robot: where the two robots part, the follower's shows.
            osg::StateSet* ss = followed_->root()->getOrCreateStateSet();
            osg::ref_ptr<osg::Material> tint = new osg::Material;
            tint->setDiffuse(osg::Material::FRONT_AND_BACK, {0.2f, 0.9f, 1.f, 0.45f});
            tint->setAmbient(osg::Material::FRONT_AND_BACK, {0.1f, 0.4f, 0.5f, 0.45f});
            ss->setAttribute(tint.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
            ss->setTextureMode(0, GL_TEXTURE_2D,
                               osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
            ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
            ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
        }
    }

    lods_ = LodForcing(robot_root());
    lods_.set(settings.lod_level);
    osg::ref_ptr<osg::Node> lit = default_light();
    lit->asGroup()->addChild(world_.get());
    lit->asGroup()->addChild(robot_root());
    if (followed_) lit->asGroup()->addChild(followed_->root());
    feet_ = new osg::Geode;
    segments_ = dynamic_lines(GL_LINES, {1.f, 0.85f, 0.1f, 1.f});
    contacts_ = dynamic_lines(GL_POINTS, {1.f, 0.15f, 0.15f, 1.f});
    feet_->addDrawable(segments_.get());
    feet_->addDrawable(contacts_.get());
    osg::StateSet* ss = feet_->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);  // probes run inside the terrain
    ss->setAttributeAndModes(new osg::Point(6.f));
    ss->setRenderBinDetails(20, "RenderBin");
    feet_->setNodeMask(0);
    // The feet's lines are the world's positions, drawn from the world's
    // grid point (local_origin.hpp).
    osg::ref_ptr<osg::MatrixTransform> at_origin =
        new osg::MatrixTransform(osg::Matrixd::translate(origin_));
    at_origin->addChild(feet_.get());
    lit->asGroup()->addChild(at_origin.get());
    root_->addChild(lit.get());
    lit_ = lit;
    // The thesis' simulation culled back faces (pfCullFace(PFCF_BACK) in
    // pfaqua.C's set-up of its window): a polygon is seen from its front,
    // the side it winds counter-clockwise about (NPSGDL2 §2, §5). llvmpipe
    // then shades no fragment of a face turned away. Key b turns it off.
    set_back_face_culling(true);
    root_->addChild(hud_.camera());
    hud_.set_text(Hud::Block::Center, std::string("aquasim keys\n") + sim_window_keys());
    hud_.show(Hud::Block::Center, false);
    hud_.show(Hud::Block::TopLeft, false);
    const osg::BoundingSphere b = robot_root()->getBound();
    fog_ = make_fog(b, 250.0, kWater);
    fog_->setStart(50.f);
    fog_->setEnd(1200.f);
    find_part_geometry();
    update();
}

void SimScene::find_part_geometry() {
    const sim::RobotCollisions* c = sim_->collisions();
    if (!c || !robot_) return;  // a converted robot is drawn as converted
    warning_ = new osg::StateSet;
    osg::ref_ptr<osg::Material> m = new osg::Material;
    m->setColorMode(osg::Material::OFF);
    m->setAmbient(osg::Material::FRONT_AND_BACK, {0.6f, 0.05f, 0.02f, 1.f});
    m->setDiffuse(osg::Material::FRONT_AND_BACK, {1.f, 0.12f, 0.05f, 1.f});
    m->setEmission(osg::Material::FRONT_AND_BACK, {0.45f, 0.03f, 0.f, 1.f});
    warning_->setAttributeAndModes(m.get(),
                                   osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
    const Assembly& a = sim_->assembly();
    std::map<const osg::Node*, int> frame_of;
    for (std::size_t f = 0; f < a.frames.size(); ++f) frame_of[robot_->frame(int(f))] = int(f);
    part_geometry_.resize(c->part_names().size());
    warned_.assign(part_geometry_.size(), false);
    for (std::size_t p = 0; p < part_geometry_.size(); ++p) {
        // The link's frame and its static frames below it, not the moving
        // frames that hang from them (their parts are their own).
        std::vector<osg::Group*> todo{robot_->frame(c->part_frame(int(p)))};
        while (!todo.empty()) {
            osg::Group* g = todo.back();
            todo.pop_back();
            for (unsigned i = 0; i < g->getNumChildren(); ++i) {
                osg::Node* child = g->getChild(i);
                auto f = frame_of.find(child);
                if (f == frame_of.end())
                    part_geometry_[p].push_back({child, child->getStateSet()});
                else if (a.frames[std::size_t(f->second)].kind == FrameKind::Static)
                    todo.push_back(child->asGroup());
            }
        }
    }
}

void SimScene::update_collisions() {
    const sim::RobotCollisions* c = sim_->collisions();
    if (!c) return;
    const sim::CollisionFrame& f = sim_->frame().collisions;
    std::vector<bool> now(warned_.size(), false);
    for (const sim::PartPair& p : f.contacts) {
        if (std::size_t(p.a) < now.size()) now[std::size_t(p.a)] = true;
        if (p.b >= 0 && std::size_t(p.b) < now.size()) now[std::size_t(p.b)] = true;
    }
    if (!f.contacts.empty())
        last_pair_ = c->name(f.contacts.back().a) + " + " + c->name(f.contacts.back().b);
    for (std::size_t p = 0; p < warned_.size(); ++p) {
        if (now[p] == warned_[p]) continue;
        warned_[p] = now[p];
        for (Drawn& d : part_geometry_[p]) {
            if (now[p]) {
                // The warning's material over the node's own state.
                osg::ref_ptr<osg::StateSet> warned =
                    d.own ? new osg::StateSet(*d.own, osg::CopyOp::SHALLOW_COPY)
                          : new osg::StateSet;
                warned->merge(*warning_);
                d.node->setStateSet(warned.get());
            } else {
                d.node->setStateSet(d.own.get());
            }
        }
    }
}

bool SimScene::drawn_as_colliding(const std::string& name) const {
    const sim::RobotCollisions* c = sim_->collisions();
    if (!c) return false;
    const auto& names = c->part_names();
    auto it = std::find(names.begin(), names.end(), name);
    return it != names.end() && warned_.at(std::size_t(it - names.begin()));
}

void SimScene::advance_to(double seconds) {
    if (start_ < 0) start_ = seconds - sim_->time();
    frame_rate_.tick(seconds);
    const double dt = sim_->settings().dt;
    int budget = std::max(1, int(0.25 / dt));
    while (sim_->time() + dt <= seconds - start_ && budget-- > 0 && !sim_->stopped()) step();
    if (budget <= 0) start_ = seconds - sim_->time();  // too slow for real time: let the clock slip
    update();
}

void SimScene::run_for(double seconds) {
    const long steps = std::lround(seconds / sim_->settings().dt);
    for (long i = 0; i < steps && !sim_->stopped(); ++i) step();
    update();
}

void SimScene::step() {
    sim_->step();
    if (follower_) follower_->follow(*sim_);
}

void SimScene::update() {
    Posture p = sim_->posture();
    const Assembly& a = sim_->assembly();
    for (int j = 0; j < 3; ++j)
        if (a.find_frame(kBoomJoints[j]) >= 0)
            p.set_angle(a, kBoomJoints[j], p.angle(a, kBoomJoints[j]) + boom_[std::size_t(j)]);
    if (robot_)
        robot_->set_posture(p);
    else
        converted_robot_->set_posture(p);
    if (followed_ && follower_->pose(p)) followed_->set_posture(p);
    if (feet_on_) update_feet();
    update_collisions();
    // osgText lays the glyphs out again and re-uploads them on every
    // setText: only when the line changes (every 0.1 s of the walk).
    std::string status = status_line();
    if (status != status_) {
        hud_.set_text(Hud::Block::BottomLeft, status);
        status_ = std::move(status);
    }
    if (stats_on_)
        hud_.set_text(Hud::Block::TopLeft, statistics_text(frame_rate_.per_second(), stats_));
}

osg::Vec3 SimScene::local(const Vec3d& p) const {
    return {float(p.x() - origin_.x()), float(p.y() - origin_.y()), float(p.z() - origin_.z())};
}

void SimScene::update_feet() {
    std::vector<osg::Vec3> lines, points;
    for (int leg = 0; leg < 6; ++leg)
        for (const sim::Segment& s : sim_->cast_segments(leg)) {
            lines.push_back(local(s.from));
            lines.push_back(local(s.to));
        }
    // The contact points of each leg's last touchdown.
    std::array<bool, 6> seen{};
    const auto& downs = sim_->touchdowns();
    for (auto it = downs.rbegin(); it != downs.rend(); ++it) {
        if (it->leg < 0 || it->leg > 5 || seen[std::size_t(it->leg)]) continue;
        seen[std::size_t(it->leg)] = true;
        for (const Vec3d& c : it->pad.contact_points) points.push_back(local(c));
    }
    set_points(*segments_, lines);
    set_points(*contacts_, points);
}

osg::Node* SimScene::robot_root() const {
    return robot_ ? static_cast<osg::Node*>(robot_->root()) : converted_robot_->root();
}

osg::Vec3d SimScene::body_position() const {
    const Vec3d& b = sim_->frame().body_pos;
    return {b.x(), b.y(), b.z()};
}

ViewPoint SimScene::follow_view() const {
    const osg::Vec3d body = body_position();
    const osg::Vec3d center = body - osg::Vec3d(0, 50, 0);
    // The azimuth turns with the start's heading: a walk started facing
    // elsewhere is seen as the default walk is.
    const double kDeg = osg::PI / 180,
                 az = (follow_.azimuth_deg + sim_->settings().start.heading_deg) * kDeg,
                 el = follow_.elevation_deg * kDeg;
    const osg::Vec3d toward_eye(std::cos(el) * std::cos(az), std::sin(el),
                                std::cos(el) * std::sin(az));
    return {center + toward_eye * follow_.distance_cm, center, osg::Vec3d(0, 1, 0)};
}

osg::Vec4 SimScene::clear_color() const { return fog_on_ ? kWater : kAir; }

std::string SimScene::status_line() const {
    const sim::FrameRecord& f = sim_->frame();
    std::string water;
    for (int leg = 0; leg < 6; ++leg)
        if (f.feet[std::size_t(leg)].in_water)
            water += (water.empty() ? "" : ",") + std::to_string(leg + 1);
    std::string collisions;
    if (sim_->collisions()) {
        const sim::SimCounters& c = sim_->counters();
        collisions = "\ncollisions " + std::to_string(c.terrain_collisions + c.self_collisions) +
                     (last_pair_.empty() ? "" : "  last: " + last_pair_);
    }
    char buf[600];
    std::snprintf(buf, sizeof buf,
                  "t %.1f s  speed %.0f%%  turn %.0f deg/s  gait %s  placement %s\n"
                  "feet in contact %d/6  stability margin %.1f cm  water: %s%s%s",
                  sim_->time(), 100 * speed_, turn_, sim_->gait().name().c_str(),
                  sim_->placement().name().c_str(), f.feet_in_contact, f.stability_margin_cm,
                  water.empty() ? "no foot" : ("feet " + water).c_str(), collisions.c_str(),
                  sim_->stopped() ? ("\nstopped: " + sim_->stop_reason()).c_str() : "");
    return buf;
}

void SimScene::set_fog(bool on) {
    fog_on_ = on;
    edit_state_set(*root_, drawn_, [&](osg::StateSet& ss) {
        ss.setAttributeAndModes(fog_.get(),
                                on ? osg::StateAttribute::ON : osg::StateAttribute::OFF);
    });
    apply_clear();
}

void SimScene::set_camera(osg::Camera* camera) {
    camera_ = camera;
    osg::View* view = camera ? camera->getView() : nullptr;
    const osg::FrameStamp* stamp = view ? view->getFrameStamp() : nullptr;
    drawn_.set_frame_stamp(stamp);
    hud_.set_frame_stamp(stamp);
    apply_clear();
}

void SimScene::apply_clear() {
    if (camera_) camera_->setClearColor(clear_color());
}

void SimScene::set_show_feet(bool on) {
    feet_on_ = on;
    feet_->setNodeMask(on ? ~0u : 0u);
    if (on) update_feet();
}

void SimScene::toggle_stats() {
    stats_on_ = !stats_on_;
    hud_.show(Hud::Block::TopLeft, stats_on_);
}

void SimScene::toggle_help() { hud_.show(Hud::Block::Center, !hud_.shown(Hud::Block::Center)); }

void SimScene::toggle_texturing() {
    textures_on_ = !textures_on_;
    edit_state_set(*root_, drawn_, [&](osg::StateSet& ss) {
        ss.setTextureMode(0, GL_TEXTURE_2D,
                          (textures_on_ ? osg::StateAttribute::ON : osg::StateAttribute::OFF) |
                              osg::StateAttribute::OVERRIDE);
    });
}

void SimScene::set_back_face_culling(bool on) {
    culling_on_ = on;
    edit_state_set(*lit_, drawn_, [&](osg::StateSet& ss) {
        ss.setMode(GL_CULL_FACE, on ? osg::StateAttribute::ON : osg::StateAttribute::OFF);
    });
}

void SimScene::change_speed(double delta) {
    speed_ = std::clamp(std::round((speed_ + delta) * 5) / 5, 0.0,
                        1.0);  // 20% steps, as the thesis' arrows
    sim_->set_speed(speed_);
}

void SimScene::change_turn(double delta) {
    turn_ += delta;
    sim_->set_turn(turn_);
}

void SimScene::next_gait() {
    const auto names = sim::gait_names();
    auto it = std::find(names.begin(), names.end(), sim_->gait().name());
    sim_->set_gait(it == names.end() || std::next(it) == names.end() ? names.front()
                                                                     : *std::next(it));
}

void SimScene::next_placement() {
    const auto names = sim::placement_names();
    auto it = std::find(names.begin(), names.end(), sim_->placement().name());
    sim_->set_placement(it == names.end() || std::next(it) == names.end() ? names.front()
                                                                          : *std::next(it));
}

void SimScene::reset() {
    sim_->reset();
    if (follower_) follower_->start(*sim_);
    last_pair_.clear();
    start_ = -1;
    update();
}

void SimScene::move_boom(int joint, double delta) {
    boom_[std::size_t(joint)] += delta;
    update();
}

}  // namespace gdl::viewer
