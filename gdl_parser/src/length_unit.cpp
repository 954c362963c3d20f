#include "gdl/length_unit.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace gdl {
namespace {

struct LengthUnit {
    const char* name;
    double metres;
};
constexpr LengthUnit kUnits[] = {{"m", 1.0},     {"cm", 0.01},   {"mm", 0.001},
                                 {"km", 1000.0}, {"in", 0.0254}, {"ft", 0.3048}};

}  // namespace

std::optional<double> metres_per_unit(std::string_view name) {
    for (const LengthUnit& u : kUnits)
        if (name == u.name) return u.metres;
    return std::nullopt;
}

double model_file_scale(const std::string& path, double target_metres) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext != ".glb" && ext != ".gltf") return 1.0;
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.compare(0, 4, "glTF") == 0) {
        // A .glb: a 12-byte header, then the JSON chunk's length, type, text.
        std::uint32_t length = 0;
        if (text.size() < 20 || text.compare(16, 4, "JSON") != 0) return 1.0;
        std::memcpy(&length, text.data() + 12, 4);
        text = text.substr(20, length);
    }
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) return 1.0;
    const nlohmann::json* unit = nullptr;
    if (j.contains("asset") && j["asset"].contains("extras") &&
        j["asset"]["extras"].contains("gdl") && j["asset"]["extras"]["gdl"].contains("unit"))
        unit = &j["asset"]["extras"]["gdl"]["unit"];
    if (unit && *unit == "unknown") return 1.0;
    return 1.0 / target_metres;
}

namespace {
constexpr std::string_view kUnitNode = "gdl2gltf unit: ";
}

std::string unit_node_name(const std::string& unit) { return std::string(kUnitNode) + unit; }

std::string unit_of_unit_node(std::string_view node_name) {
    if (node_name.substr(0, kUnitNode.size()) != kUnitNode) return "";
    const std::string unit(node_name.substr(kUnitNode.size()));
    return metres_per_unit(unit) ? unit : "";
}

std::string known_length_units() {
    std::string s;
    for (const LengthUnit& u : kUnits) s += (s.empty() ? "" : ", ") + std::string(u.name);
    return s;
}

}  // namespace gdl
