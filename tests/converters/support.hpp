// Helpers shared by the converter tests: conversion of a source file
// through the library, the glTF validator, glTF read back by hand (scratch
// directories and running programs: test_support.hpp).
#pragma once

#include "gdl/convert.hpp"
#include "test_support.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace gdl::test {

// Converts `input` (after `libraries`) to `output` as gdl2gltf would, with
// the real image reader. Throws what the library throws.
ExportModel load_and_flatten(const std::string& input, const std::vector<std::string>& libraries,
                             const ExportOptions& options, Scene& scene,
                             Diagnostics* diagnostics = nullptr);
void convert_to(const std::string& input, const std::string& output,
                const std::vector<std::string>& libraries = {}, bool keep_order = false,
                double scale = 1.0);

// The validator's reports for `files` (one JSON report each). Fails the
// test if node or the validator cannot run.
struct ValidatorReport {
    std::string file;
    int errors = 0, warnings = 0, infos = 0, hints = 0;
    std::string messages;  // each message on a line, for the failure output
    int total() const { return errors + warnings + infos + hints; }
};
std::vector<ValidatorReport> validate(const std::vector<std::string>& files);

// The JSON of a .gltf file, or of a .glb's JSON chunk.
nlohmann::json read_gltf_json(const std::string& path);

// A glTF node's local matrix (column vectors) from `matrix` or TRS.
Mat4d gltf_local_matrix(const nlohmann::json& node);
// Every named node's matrix in the scene's root frame, by name.
std::map<std::string, Mat4d> gltf_world_matrices(const nlohmann::json& gltf);

// Libraries (materials.gdl, textures.gdl) that the models of `dir` expect
// to be loaded first, as the 1994 simulation did.
std::vector<std::string> model_libraries(const std::string& dir);
// Every model in models/ (not the libraries), sorted.
std::vector<std::string> all_models();

std::string data(const std::string& name);  // tests/converters/data/<name>

// A converted glTF file read back by hand: the JSON and the binary buffer,
// with accessors decoded to floats (attributes) or integers (indices).
class GltfFile {
public:
    explicit GltfFile(const std::string& path);  // .glb or .gltf (+ .bin)
    const nlohmann::json& json() const { return json_; }
    std::vector<float> floats(int accessor) const;  // components flattened
    std::vector<std::uint32_t> indices(int accessor) const;
    std::vector<std::uint8_t> view_bytes(int buffer_view) const;
    // Every primitive of every mesh, as (mesh, primitive) JSON pairs.
    std::vector<nlohmann::json> primitives() const;
    int triangle_count() const;  // over all mode-4 primitives

private:
    nlohmann::json json_;
    std::vector<std::uint8_t> bin_;
};

}  // namespace gdl::test
