// Gaits from Python: the C++ plug-in interface (gdl/sim/gait.hpp) as
// aquasim.Gait, which Python subclasses implement, and what a gait sees and
// plans (GaitView, StepPlan) with their numbers as numpy arrays.
#include "bindings.hpp"

#include "gdl/sim/foot_placement.hpp"
#include "gdl/sim/gait.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>

namespace aquasim {

using namespace gdl::sim;

namespace {

static_assert(sizeof(gdl::Vec3d) == 3 * sizeof(double), "feet are read as a (6, 3) array");

// A numpy array over `data`, a member of the C++ object behind `owner`,
// which the array keeps alive: writing an element writes the object.
template <class T>
py::array_t<T> view_of(py::handle owner, T* data, std::vector<py::ssize_t> shape) {
    return py::array_t<T>(std::move(shape), data, owner);
}

// `value` as `count` rows of `width` numbers into `out`; ValueError
// naming `what` when its shape is another.
template <class T>
void assign_rows(T* out, py::ssize_t count, py::ssize_t width, const py::handle& value,
                 const char* what) {
    auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(value);
    const bool flat = width == 1 && a && a.ndim() == 1;
    if (!a || !(flat || a.ndim() == 2) || a.shape(0) != count || (!flat && a.shape(1) != width))
        throw py::value_error(std::string(what) + " must be an array of shape (" +
                              std::to_string(count) +
                              (width == 1 ? ",)" : ", " + std::to_string(width) + ")"));
    std::copy(a.data(), a.data() + count * width, out);
}

// A numpy view property `name` over `rows` x `width` numbers of the object
// at data(object) (width 1: a flat array); setting it copies an array of
// that shape in.
template <class Object, class Data>
void def_array(py::class_<Object>& c, const char* name, py::ssize_t rows, py::ssize_t width,
               Data data) {
    c.def_property(
        name,
        [=](py::object self) {
            auto* p = data(self.cast<Object&>());
            return width == 1 ? view_of(self, p, {rows}) : view_of(self, p, {rows, width});
        },
        [=](Object& o, py::handle a) { assign_rows(data(o), rows, width, a, name); });
}

std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

std::string pose_repr(const PlanarPose& p) {
    return "PlanarPose(x=" + number(p.x) + ", z=" + number(p.z) +
           ", heading_deg=" + number(p.heading_deg) + ")";
}

bool finite(const PlanarPose& p) {
    return std::isfinite(p.x) && std::isfinite(p.z) && std::isfinite(p.heading_deg);
}

// A plan from Python, checked before the simulation indexes by its legs.
template <class Name>
void check_plan(const StepPlan& p, const Name& gait_name) {
    auto where = [&] { return gait_name() + ".plan(): "; };
    std::array<bool, 6> seen{};
    for (int leg : p.legs) {
        if (leg < 0 || leg > 5)
            throw py::value_error(where() + "leg " + std::to_string(leg) + " is not a leg (0..5)");
        if (seen[std::size_t(leg)])
            throw py::value_error(where() + "leg " + std::to_string(leg) + " is listed twice");
        seen[std::size_t(leg)] = true;
        const auto& g = p.foot_goal[std::size_t(leg)];
        if (!std::isfinite(g[0]) || !std::isfinite(g[1]))
            throw py::value_error(where() + "foot_goal of leg " + std::to_string(leg) +
                                  " must be finite");
    }
    if (!finite(p.body_goal)) throw py::value_error(where() + "body_goal must be finite");
    if (!std::isfinite(p.speed_cm_s) || p.speed_cm_s < 0)
        throw py::value_error(where() + "speed_cm_s must be a finite number >= 0");
    if (!std::isfinite(p.min_duration_s) || p.min_duration_s < 0)
        throw py::value_error(where() + "min_duration_s must be a finite number >= 0");
}

std::vector<int> checked_legs(const std::vector<int>& legs) {
    for (int leg : legs)
        if (leg < 0 || leg > 5) throw py::value_error("legs are 0..5, not " + std::to_string(leg));
    return legs;
}

// aquasim.Gait's methods overridden in Python. Every call takes the GIL:
// the simulation may step with it released (Simulation.run).
class PythonGait : public Gait {
public:
    std::string name() const override { PYBIND11_OVERRIDE_PURE(std::string, Gait, name, ); }

    std::optional<StepPlan> plan(const GaitView& view) override {
        py::gil_scoped_acquire gil;
        py::function f = py::get_override(static_cast<const Gait*>(this), "plan");
        if (!f) throw py::type_error(type_name() + " must define plan(self, view)");
        py::object result = f(view);
        if (result.is_none()) return std::nullopt;
        if (!py::isinstance<StepPlan>(result))
            throw py::type_error(type_name() +
                                 ".plan() must return an aquasim.StepPlan or None, not " +
                                 std::string(py::str(result.get_type().attr("__name__"))));
        StepPlan p = result.cast<StepPlan>();
        check_plan(p, [this] { return type_name(); });
        return p;
    }

    void ball_joint_limited(int leg, const gdl::Vec3d& sole) override {
        py::gil_scoped_acquire gil;
        if (py::function f = py::get_override(static_cast<const Gait*>(this), "ball_joint_limited"))
            f(leg, py::array_t<double>(3, sole.data()));
    }
    void reset() override { PYBIND11_OVERRIDE(void, Gait, reset, ); }

private:
    // The Python subclass's name, for messages.
    std::string type_name() const {
        return py::str(py::type::handle_of(py::cast(this)).attr("__name__"));
    }
};

// An aquasim.Gait lent to a Simulation: forwards to it, and holds the
// Python object so that its overrides outlive neither the simulation's use.
class LentGait : public Gait {
public:
    explicit LentGait(py::handle owner)
        : owner_(py::reinterpret_borrow<py::object>(owner)),
          gait_(owner.cast<std::shared_ptr<Gait>>()) {
        if (!gait_) throw py::type_error("an aquasim.Gait subclass must call Gait.__init__(self)");
    }
    // The simulation may drop a gait it replaces while it steps with the
    // GIL released (a set_gait taken over between steps).
    ~LentGait() override {
        py::gil_scoped_acquire gil;
        gait_.reset();
        owner_ = py::object();
    }
    std::string name() const override { return gait_->name(); }
    std::optional<StepPlan> plan(const GaitView& view) override { return gait_->plan(view); }
    void ball_joint_limited(int leg, const gdl::Vec3d& sole) override {
        gait_->ball_joint_limited(leg, sole);
    }
    void reset() override { gait_->reset(); }

private:
    py::object owner_;
    std::shared_ptr<Gait> gait_;
};

void bind_pose_and_command(py::module_& m) {
    py::class_<PlanarPose>(m, "PlanarPose",
                           "A pose on the ground plane: world x, z (cm) and the heading "
                           "(degrees from +X toward +Z, clockwise seen from above).")
        .def(py::init([](double x, double z, double h) {
                 return PlanarPose{x, z, h};
             }),
             py::arg("x") = 0.0, py::arg("z") = 0.0, py::arg("heading_deg") = 0.0)
        .def_readwrite("x", &PlanarPose::x)
        .def_readwrite("z", &PlanarPose::z)
        .def_readwrite("heading_deg", &PlanarPose::heading_deg)
        .def("__eq__",
             [](const PlanarPose& a, const PlanarPose& b) {
                 return a.x == b.x && a.z == b.z && a.heading_deg == b.heading_deg;
             })
        .def("__repr__", &pose_repr);

    py::class_<GaitCommand>(m, "GaitCommand",
                            "The commanded motion: a speed along a direction relative to the "
                            "body's heading, and a turn rate.")
        .def(py::init([](double speed, double direction, double turn) {
                 return GaitCommand{speed, direction, turn};
             }),
             py::arg("speed_cm_s") = 0.0, py::arg("direction_deg") = 0.0,
             py::arg("turn_deg_s") = 0.0)
        .def_readwrite("speed_cm_s", &GaitCommand::speed_cm_s)
        .def_readwrite("direction_deg", &GaitCommand::direction_deg)
        .def_readwrite("turn_deg_s", &GaitCommand::turn_deg_s)
        .def("moving", &GaitCommand::moving)
        .def("__repr__", [](const GaitCommand& c) {
            return "GaitCommand(speed_cm_s=" + number(c.speed_cm_s) +
                   ", direction_deg=" + number(c.direction_deg) +
                   ", turn_deg_s=" + number(c.turn_deg_s) + ")";
        });
}

void bind_view_and_plan(py::module_& m) {
    py::class_<GaitView> view(
        m, "GaitView",
        "What a gait sees when it plans a step: body (PlanarPose), feet (6, 3) "
        "sole centres in world cm, contact (6,) bool, neutral (6, 2) each "
        "foot's rest place in body coordinates (forward, rightward) cm, "
        "foothold_offset (6, 2) where each foot stands less where its gait planned it (x, z "
        "cm: the simulation moved it off a step's edge), command (GaitCommand). The arrays are "
        "views into the GaitView.");
    view.def(py::init<>())
        .def_readwrite("body", &GaitView::body)
        .def_readwrite("command", &GaitView::command);
    def_array(view, "feet", 6, 3, [](GaitView& v) { return v.feet[0].data(); });
    def_array(view, "contact", 6, 1, [](GaitView& v) { return v.contact.data(); });
    def_array(view, "neutral", 6, 2, [](GaitView& v) { return v.neutral[0].data(); });
    def_array(view, "foothold_offset", 6, 2,
              [](GaitView& v) { return v.foothold_offset[0].data(); });

    py::class_<StepPlan> plan(
        m, "StepPlan",
        "One step: legs (0-based) that swing together, the body's goal "
        "(PlanarPose), foot_goal (6, 2) x, z of each swinging leg's sole, the "
        "body's speed along its path (cm/s), a minimum duration (s) and "
        "whether the body comes to rest at the goal. foot_goal is a view into "
        "the plan; legs is read as a copy and set whole.");
    plan.def(py::init([](const std::vector<int>& legs, const PlanarPose& body_goal,
                         py::handle foot_goal, double speed, double min_duration, bool rest) {
                 StepPlan p;
                 p.legs = checked_legs(legs);
                 p.body_goal = body_goal;
                 if (!foot_goal.is_none())
                     assign_rows(p.foot_goal[0].data(), 6, 2, foot_goal, "foot_goal");
                 p.speed_cm_s = speed;
                 p.min_duration_s = min_duration;
                 p.ends_at_rest = rest;
                 return p;
             }),
             py::arg("legs") = std::vector<int>{}, py::arg("body_goal") = PlanarPose{},
             py::arg("foot_goal") = py::none(), py::arg("speed_cm_s") = 0.0,
             py::arg("min_duration_s") = 0.0, py::arg("ends_at_rest") = false)
        .def_property(
            "legs",
            [](const StepPlan& p) {
                py::array_t<int> a(py::ssize_t(p.legs.size()), p.legs.data());
                a.attr("setflags")(py::arg("write") = false);
                return a;
            },
            [](StepPlan& p, const std::vector<int>& legs) { p.legs = checked_legs(legs); })
        .def_readwrite("body_goal", &StepPlan::body_goal)
        .def_readwrite("speed_cm_s", &StepPlan::speed_cm_s)
        .def_readwrite("min_duration_s", &StepPlan::min_duration_s)
        .def_readwrite("ends_at_rest", &StepPlan::ends_at_rest)
        .def("__repr__", [](const StepPlan& p) {
            std::string legs;
            for (int l : p.legs) legs += (legs.empty() ? "" : ", ") + std::to_string(l);
            return "StepPlan(legs=[" + legs + "], body_goal=" + pose_repr(p.body_goal) +
                   ", speed_cm_s=" + number(p.speed_cm_s) + ")";
        });
    def_array(plan, "foot_goal", 6, 2, [](StepPlan& p) { return p.foot_goal[0].data(); });
}

void bind_gait_class(py::module_& m) {
    py::class_<Gait, PythonGait, std::shared_ptr<Gait>>(
        m, "Gait",
        "A gait: which legs step when, and where they and the body go (gdl/sim/gait.hpp). "
        "Subclass it in Python and define name(self) -> str and plan(self, view) -> StepPlan or "
        "None; ball_joint_limited(self, leg, sole) and reset(self) may be overridden too. "
        "Call Gait.__init__(self) from your __init__.")
        .def(py::init<>())
        .def("name", &Gait::name)
        .def("plan", &Gait::plan, py::arg("view"),
             "Called between steps; None: nothing to do, the robot stands.")
        .def(
            "ball_joint_limited",
            [](Gait& g, int leg, const std::array<double, 3>& sole) {
                g.ball_joint_limited(leg, gdl::Vec3d(sole[0], sole[1], sole[2]));
            },
            py::arg("leg"), py::arg("sole"),
            "The ball joint of `leg` reached its limit; its sole now lies at `sole` (cm).")
        .def("reset", &Gait::reset, "The simulation was reset to the rest posture.")
        .def("__repr__", [](const Gait& g) { return "<aquasim.Gait '" + g.name() + "'>"; });

    m.def(
        "make_gait",
        [](const std::string& name) {
            const auto names = gait_names();
            if (std::find(names.begin(), names.end(), name) == names.end()) {
                std::string known;
                for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
                throw py::value_error("unknown gait '" + name + "' (known: " + known + ")");
            }
            return std::shared_ptr<Gait>(make_gait(name));
        },
        py::arg("name"), "A built-in gait (gait_names()), whose plan() Python may call.");
    m.def("gait_names", &gait_names, "The built-in gaits' names.");
    m.def("placement_names", &placement_names, "The foot placements' names.");
}

void bind_planning_helpers(py::module_& m) {
    m.def("advance", &advance, py::arg("start"), py::arg("command"), py::arg("seconds"),
          "The pose reached from `start` holding `command` for `seconds`.");
    m.def(
        "to_world",
        [](const PlanarPose& pose, const std::array<double, 2>& point) {
            auto w = to_world(pose, point);
            return py::array_t<double>(2, w.data());
        },
        py::arg("pose"), py::arg("body_point"),
        "A body-frame point (forward, rightward) placed by `pose`: numpy (2,) x, z.");
    m.def("group_centre", &group_centre, py::arg("view"), py::arg("legs"),
          "walk.C's tripod position: the mean over `legs` of each foot less its rest offset.");
    m.attr("MAX_SPEED") = kMaxSpeed;
    m.attr("STRIDE_TIME") = kStrideTime;
    m.attr("MAX_FOOT_LIFT") = kMaxFootLift;
    m.attr("FOOT_RADIUS") = kFootRadius;
    m.attr("ROBOT_HEIGHT") = kRobotHeight;
    m.attr("MAX_ACCELERATION") = kMaxAcceleration;
}

}  // namespace

std::unique_ptr<Gait> lend_gait(py::handle gait) {
    if (!py::isinstance<Gait>(gait))
        throw py::type_error("gait must be a name or an aquasim.Gait, not " +
                             std::string(py::str(gait.get_type().attr("__name__"))));
    return std::make_unique<LentGait>(gait);
}

void bind_gaits(py::module_& m) {
    bind_pose_and_command(m);
    bind_view_and_plan(m);
    bind_gait_class(m);
    bind_planning_helpers(m);
}

}  // namespace aquasim
