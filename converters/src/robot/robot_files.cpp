// What the URDF and MJCF writers share: meshes as binary STL, numbers.
#include "robot_writers.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace gdl {

std::string number(double v) {
    if (std::fabs(v) < 1e-12) v = 0;
    char s[32];
    std::snprintf(s, sizeof s, "%.9g", v);
    return s;
}

std::string numbers(const Vec3d& v) {
    return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}

std::string mesh_folder(const std::string& path) {
    const std::filesystem::path p(path);
    return (p.parent_path() / p.stem()).string();
}

std::string mesh_folder_name(const std::string& path) {
    return std::filesystem::path(path).stem().string();
}

namespace {

void add_meshes(OutputSet& outputs, const RobotModel& robot, const std::string& path) {
    const std::string folder = mesh_folder(path);
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw OutputError("cannot create directory '" + folder + "': " + ec.message());
    for (const RobotMesh& mesh : robot.meshes) {
        // Binary STL: an 80-byte header, a count, then per triangle its
        // normal, three corners and a zero attribute word (little-endian).
        std::string bytes(80, '\0');
        const std::string header = "gdl2gltf " + robot.name + " " + mesh.name + " (metres)";
        std::memcpy(bytes.data(), header.data(), std::min<std::size_t>(header.size(), 80));
        const std::uint32_t count = std::uint32_t(mesh.triangles.size() / 3);
        bytes.append(reinterpret_cast<const char*>(&count), 4);
        for (std::size_t i = 0; i + 2 < mesh.triangles.size(); i += 3) {
            const Vec3f& a = mesh.triangles[i];
            const Vec3f& b = mesh.triangles[i + 1];
            const Vec3f& c = mesh.triangles[i + 2];
            Vec3f n = (b - a).cross(c - a);
            n = n.norm() > 0 ? Vec3f(n.normalized()) : Vec3f(0, 0, 1);
            const Vec3f* corners[] = {&n, &a, &b, &c};
            for (const Vec3f* v : corners)
                bytes.append(reinterpret_cast<const char*>(v->data()), 12);
            bytes.append(2, '\0');
        }
        outputs.add(folder + "/" + mesh.name + ".stl").write(bytes);
    }
}

}  // namespace

void commit_robot_files(const RobotModel& robot, const std::string& path, const std::string& text) {
    OutputSet outputs;
    add_meshes(outputs, robot, path);
    outputs.add(path).write(text);
    outputs.commit();
}

}  // namespace gdl
