#include "gdl/length_unit.hpp"

namespace gdl {
namespace {

struct LengthUnit {
    const char* name;
    double metres;
};
constexpr LengthUnit kUnits[] = {{"m", 1.0},     {"cm", 0.01},  {"mm", 0.001},
                                 {"km", 1000.0}, {"in", 0.0254}, {"ft", 0.3048}};

}  // namespace

std::optional<double> metres_per_unit(std::string_view name) {
    for (const LengthUnit& u : kUnits)
        if (name == u.name) return u.metres;
    return std::nullopt;
}

std::string known_length_units() {
    std::string s;
    for (const LengthUnit& u : kUnits) s += (s.empty() ? "" : ", ") + std::string(u.name);
    return s;
}

}  // namespace gdl
