// Posture files: a walk as JSON samples, for recording one without the
// simulation (gdl2gltf ROBOT.assembly --animate WALK.json).
#include "gdl/walk_recording.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <fstream>
#include <iterator>

namespace gdl {
namespace {

using json = nlohmann::json;

// nlohmann reports a syntax error by byte offset: the diagnostic wants the
// line, column and the line's text.
[[noreturn]] void syntax_error(const std::string& path, const std::string& text, std::size_t byte,
                               const std::string& what) {
    Diagnostic d;
    d.file = path;
    const std::size_t at = std::min(byte > 0 ? byte - 1 : 0, text.size());
    const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t begin = line_start == std::string::npos || at == 0 ? 0 : line_start + 1;
    d.line =
        std::uint32_t(1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(begin), '\n'));
    d.column = std::uint32_t(at - begin + 1);
    const std::size_t end = text.find('\n', begin);
    d.source_line = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (d.source_line.size() > 200)
        d.source_line.clear();
    else
        d.caret = d.column;
    // "[json.exception.parse_error.101] parse error at line 1, column 2: x": keep x.
    const std::size_t colon = what.find(": ");
    d.message = colon == std::string::npos ? what : what.substr(colon + 2);
    throw ParseError(d);
}

class SampleReader {
public:
    SampleReader(const Assembly& a, const std::string& path) : a_(a), path_(path) {}

    PostureSample read(const json& j, std::size_t index) {
        where_ = path_ + ": sample " + std::to_string(index);
        if (!j.is_object()) fail("", "is not an object");
        PostureSample s;
        s.posture = rest_posture(a_);
        s.time = number(j, "t");
        for (const auto& [key, value] : j.items())
            if (key != "t" && key != "joints" && key != "free")
                fail(key, "is not a sample key (t, joints, free)");
        if (j.contains("joints")) read_joints(j["joints"], s.posture);
        if (j.contains("free")) read_free(j["free"], s.posture);
        return s;
    }

private:
    [[noreturn]] void fail(const std::string& key, const std::string& message) const {
        throw Error(where_ + (key.empty() ? "" : ": '" + key + "'") + " " + message);
    }
    double number(const json& j, const std::string& key) const {
        if (!j.contains(key)) fail(key, "is missing");
        if (!j[key].is_number()) fail(key, "is not a number");
        return j[key].get<double>();
    }
    int frame(const std::string& name, FrameKind kind) const {
        const int f = a_.find_frame(name);
        if (f < 0) fail(name, "is not a frame of the assembly '" + a_.name + "'");
        if (a_.frames[std::size_t(f)].kind != kind)
            fail(name, std::string("is a ") + to_string(a_.frames[std::size_t(f)].kind) +
                           " frame, not a " + to_string(kind) + " frame");
        return f;
    }
    std::vector<double> numbers(const json& j, const std::string& key, std::size_t n) const {
        if (!j.is_array() || j.size() != n) fail(key, "needs " + std::to_string(n) + " numbers");
        std::vector<double> v;
        for (const json& x : j) {
            if (!x.is_number()) fail(key, "needs " + std::to_string(n) + " numbers");
            v.push_back(x.get<double>());
        }
        return v;
    }
    void read_joints(const json& joints, Posture& p) const {
        if (!joints.is_object()) fail("joints", "is not an object of joint angles");
        for (const auto& [name, value] : joints.items()) {
            const int f = frame(name, FrameKind::Joint);
            if (!value.is_number()) fail(name, "is not an angle in degrees");
            p.angles[std::size_t(f)] = value.get<double>();
        }
    }
    void read_free(const json& free, Posture& p) const {
        if (!free.is_object()) fail("free", "is not an object of free-frame placements");
        for (const auto& [name, value] : free.items()) {
            const int f = frame(name, FrameKind::Free);
            if (!value.is_object()) fail(name, "is not an object with translation and rotation");
            Mat4d& m = p.placements[std::size_t(f)];
            for (const auto& [key, v] : value.items()) {
                if (key == "translation") {
                    const auto t = numbers(v, name + ".translation", 3);
                    m.block<3, 1>(0, 3) = Vec3d(t[0], t[1], t[2]);
                } else if (key == "rotation") {
                    const auto q = numbers(v, name + ".rotation", 4);
                    const Eigen::Quaterniond r(q[3], q[0], q[1], q[2]);
                    if (std::abs(r.norm() - 1) > 1e-3)
                        fail(name + ".rotation", "is not a unit quaternion (x y z w)");
                    m.block<3, 3>(0, 0) = r.normalized().toRotationMatrix();
                } else {
                    fail(name + "." + key, "is not a placement key (translation, rotation)");
                }
            }
        }
    }

    const Assembly& a_;
    std::string path_, where_;
};

}  // namespace

std::vector<PostureSample> read_posture_samples(const Assembly& a, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open posture file '" + path + "'");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        syntax_error(path, text, e.byte, e.what());
    }
    if (!j.is_object() || !j.contains("samples") || !j["samples"].is_array())
        throw Error(path + ": a posture file is an object with a \"samples\" array");
    std::vector<PostureSample> samples;
    SampleReader reader(a, path);
    for (std::size_t i = 0; i < j["samples"].size(); ++i)
        samples.push_back(reader.read(j["samples"][i], i));
    return samples;
}

}  // namespace gdl
