# Benchmark programs (bench/README.md, /work BENCH_JSON convention): each
# target is named after its file, takes --quick and --json FILE, prints a
# table and measures its ratio side by side in one run. Not tests.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_executable(assembly_posture_bench assembly_posture_bench.cpp)
target_link_libraries(assembly_posture_bench PRIVATE gdl_assembly nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(assembly_posture_bench PRIVATE GDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
