// Reads an animated glTF back by hand, as a viewer would play it: each
// node's default TRS (or matrix), replaced at time t by its channels,
// interpolated LINEAR (lerp, slerp), and composed down the node tree.
#pragma once

#include "support.hpp"

#include "gdl/scene.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <string>

namespace gdl::test {

class AnimatedGltf {
public:
    explicit AnimatedGltf(const std::string& path) : file_(path) {
        const auto& j = file_.json();
        for (std::size_t n = 0; n < j["nodes"].size(); ++n) {
            by_name_.emplace(j["nodes"][n].value("name", ""), int(n));
            for (const auto& c : j["nodes"][n].value("children", nlohmann::json::array()))
                parent_[c.get<int>()] = int(n);
        }
        if (j.contains("animations"))
            for (const auto& ch : j["animations"][0]["channels"]) {
                const auto& s = j["animations"][0]["samplers"][ch["sampler"].get<std::size_t>()];
                Channel c;
                c.times = file_.floats(s["input"]);
                c.values = file_.floats(s["output"]);
                c.rotation = ch["target"]["path"] == "rotation";
                channels_[{ch["target"]["node"].get<int>(), c.rotation}] = c;
            }
    }
    const GltfFile& file() const { return file_; }
    int node(const std::string& name) const {
        const auto it = by_name_.find(name);
        return it == by_name_.end() ? -1 : it->second;
    }
    int parent(int n) const {
        const auto it = parent_.find(n);
        return it == parent_.end() ? -1 : it->second;
    }
    bool animated(int n, bool rotation) const { return channels_.count({n, rotation}) > 0; }
    std::size_t keys(int n, bool rotation) const {
        return channels_.at({n, rotation}).times.size();
    }

    Mat4d local(int n, double t) const {
        const auto& node = file_.json()["nodes"][std::size_t(n)];
        Mat4d m = Mat4d::Identity();
        if (node.contains("matrix")) {
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m(r, c) = node["matrix"][c * 4 + r].get<double>();
            return m;
        }
        Eigen::Vector3d tr(0, 0, 0);
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
        if (node.contains("translation"))
            for (int i = 0; i < 3; ++i) tr[i] = node["translation"][i].get<double>();
        if (node.contains("rotation")) {
            const auto& r = node["rotation"];
            q = Eigen::Quaterniond(r[3].get<double>(), r[0].get<double>(), r[1].get<double>(),
                                   r[2].get<double>());
        }
        if (const auto it = channels_.find({n, false}); it != channels_.end()) {
            const auto [i, u] = it->second.at(t);
            const float* v = it->second.values.data();
            const Eigen::Vector3d a(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
            tr = a;
            // At or past the last key (u == 0) there is no next key to read.
            if (u != 0) tr += u * (Eigen::Vector3d(v[3 * i + 3], v[3 * i + 4], v[3 * i + 5]) - a);
        }
        if (const auto it = channels_.find({n, true}); it != channels_.end()) {
            const auto [i, u] = it->second.at(t);
            const float* v = it->second.values.data() + 4 * i;
            const Eigen::Quaterniond a(v[3], v[0], v[1], v[2]);
            q = u == 0 ? a : a.slerp(u, Eigen::Quaterniond(v[7], v[4], v[5], v[6]));
        }
        m.block<3, 3>(0, 0) = q.normalized().toRotationMatrix();
        m.block<3, 1>(0, 3) = tr;
        return m;
    }
    Mat4d world(int n, double t) const {
        Mat4d m = local(n, t);
        for (int p = parent(n); p >= 0; p = parent(p)) m = local(p, t) * m;
        return m;
    }

private:
    struct Channel {
        std::vector<float> times, values;
        bool rotation = false;
        // The key before t and the fraction towards the next (clamped ends).
        std::pair<std::size_t, double> at(double t) const {
            if (t <= times.front() || times.size() == 1) return {0, 0.0};
            if (t >= times.back()) return {times.size() - 1, 0.0};
            const std::size_t i =
                std::size_t(std::upper_bound(times.begin(), times.end(), float(t)) -
                            times.begin()) -
                1;
            if (i + 1 >= times.size()) return {i, 0.0};
            return {i, (t - times[i]) / (double(times[i + 1]) - times[i])};
        }
    };
    GltfFile file_;
    std::map<std::string, int> by_name_;
    std::map<int, int> parent_;
    std::map<std::pair<int, bool>, Channel> channels_;
};

}  // namespace gdl::test
