// The models together use the whole format (issue 4's list), found by
// scanning the files' words outside comments, and by the loaded geometry for
// what a word cannot show (a concave polygon).
#include "model_support.hpp"

#include <catch2/catch.hpp>

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

using namespace models_test;

namespace {

struct Scan {
    std::map<std::string, int> words;  // lower-cased, outside comments
    int block_comments = 0, line_comments = 0;
};

void scan(const std::string& path, Scan& s) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string t = ss.str();
    for (std::size_t i = 0; i < t.size();) {
        if (t.compare(i, 2, "/*") == 0) {
            ++s.block_comments;
            std::size_t e = t.find("*/", i + 2);
            i = e == std::string::npos ? t.size() : e + 2;
        } else if (t.compare(i, 2, "//") == 0) {
            ++s.line_comments;
            std::size_t e = t.find('\n', i);
            i = e == std::string::npos ? t.size() : e;
        } else if (std::isalpha(static_cast<unsigned char>(t[i]))) {
            std::size_t j = i;
            while (j < t.size() && (std::isalnum(static_cast<unsigned char>(t[j])) || t[j] == '_'))
                ++j;
            std::string w = t.substr(i, j - i);
            for (char& c : w) c = char(std::tolower(static_cast<unsigned char>(c)));
            ++s.words[w];
            i = j;
        } else {
            ++i;
        }
    }
}

}  // namespace

TEST_CASE("the models together use every command issue 4 lists, and both comment kinds") {
    Scan s;
    for (const std::string& f : all_model_files()) scan(f, s);
    for (const char* w : {"loadunit",  "pushmatrix", "popmatrix",     "translate",   "rotate",
                          "scale",     "loadmatrix", "polygon",       "tmesh",       "swap",
                          "qstrip",    "line",       "setcolor",      "setmaterial", "settexture",
                          "settexenv", "texgen",     "vertexnormals", "begindecal",  "bounds"}) {
        INFO(w);
        CHECK(s.words[w] > 0);
    }
    CHECK(s.block_comments > 0);
    CHECK(s.line_comments > 0);
}

TEST_CASE("the models hold concave polygons (triangulated to their own area) and convex ones") {
    int concave = 0, convex = 0;
    for (const std::string& f : all_model_files()) {
        if (is_library(f)) continue;
        gdl::Session s(load_options());
        s.load(kMaterials);
        s.load(kTextures);
        s.load(f);
        for (const gdl::Node& n : s.scene().nodes)
            for (const gdl::Primitive& p : n.primitives) {
                if (p.kind != gdl::PrimitiveKind::Polygon || p.source_vertices < 4) continue;
                double area = primitive_area(n, p), hull = primitive_hull_area(n, p);
                // Ear clipping covers exactly the polygon: never more than its hull.
                CHECK(area <= hull * (1 + 1e-6) + 1e-9);
                if (area < hull * 0.98)
                    ++concave;
                else
                    ++convex;
            }
    }
    CHECK(concave >= 6);  // the numerals, the terraced block, the pond's shore
    CHECK(convex > 100);
}
