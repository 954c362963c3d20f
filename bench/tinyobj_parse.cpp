// tinyobj_parse: reads an OBJ file with tinyobjloader (Debian's
// libtinyobjloader-dev) and prints what it holds, so that bench/run can time
// tinyobjloader's parse beside gdlinfo's on the same geometry.
// Exit codes: 0 parsed, 1 usage error, 2 the file could not be read or parsed.
#include <tiny_obj_loader.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace {

void usage(std::FILE* to) {
    std::fprintf(to,
                 "Usage: tinyobj_parse [--no-triangulate] FILE.obj\n"
                 "Parses FILE.obj with tinyobjloader (ObjReader, default settings: polygons\n"
                 "triangulated) and prints its vertex, face and shape counts.\n"
                 "Exit codes: 0 parsed, 1 usage error, 2 the file could not be read or parsed.\n");
}

}  // namespace

int main(int argc, char** argv) {
    tinyobj::ObjReaderConfig config;
    std::string path;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
            usage(stdout);
            return 0;
        }
        if (!std::strcmp(argv[i], "--no-triangulate")) {
            config.triangulate = false;
        } else if (argv[i][0] == '-' || !path.empty()) {
            usage(stderr);
            return 1;
        } else {
            path = argv[i];
        }
    }
    if (path.empty()) {
        usage(stderr);
        return 1;
    }
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) {
        std::fprintf(stderr, "tinyobj_parse: %s: %s\n", path.c_str(), reader.Error().c_str());
        return 2;
    }
    if (!reader.Warning().empty())
        std::fprintf(stderr, "tinyobj_parse: %s: %s", path.c_str(), reader.Warning().c_str());
    std::size_t faces = 0;
    for (const tinyobj::shape_t& s : reader.GetShapes()) faces += s.mesh.num_face_vertices.size();
    const tinyobj::attrib_t& a = reader.GetAttrib();
    std::printf("vertices: %zu\nnormals: %zu\nfaces: %zu\nshapes: %zu\nmaterials: %zu\n",
                a.vertices.size() / 3, a.normals.size() / 3, faces, reader.GetShapes().size(),
                reader.GetMaterials().size());
    return 0;
}
