// A terrain's triangles read in pieces of the text, one thread a core,
// each piece from a guessed command start (the first line in its stretch
// that starts with `polygon`). The pieces are put together in file order,
// and a guess holds when the piece before it, read from a start that held,
// stopped exactly there (as parse_parallel's chunks): then every piece read
// what one reader would have. A guess that does not hold gives up.
#include "terrain_reader.hpp"

#include "command_reader.hpp"
#include "lower.hpp"
#include "primitive_parser.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>
#include <type_traits>

namespace gdl::detail {

namespace {

struct Piece {
    const char* start = nullptr;
    const char* stop = nullptr;     // the next piece's start
    const char* landing = nullptr;  // the first command start at or after stop
    bool ok = false;
    // It stopped at a primitive that lowering the commands one by one in the
    // compact form never holds (TerrainLayout::plain_triangles; as far as it
    // can tell: its start may be a guess that does not hold).
    bool unholdable = false;
    bool any = false;       // read a polygon
    TerrainLayout layout;   // its polygons'
    std::size_t first = 0;  // offset of its first polygon
    std::vector<Vec3f> positions, normal_list;
    std::vector<Vec2f> texcoords;
    std::vector<Vec4f> colors;
    // Quads without normals: each one's face normal (the node needs them at
    // every vertex once one of them is not planar: in off_plane).
    std::vector<Vec3f> faces;
    std::vector<OffPlane> off_plane;

    // Its arrays swapped with another's (to read into them again).
    void swap_arrays(Piece& o) {
        positions.swap(o.positions);
        normal_list.swap(o.normal_list);
        faces.swap(o.faces);
        texcoords.swap(o.texcoords);
        colors.swap(o.colors);
    }
};

bool starts_polygon(const char* p, const char* end) {
    return parser::keyword_parser::match_letters(p, end, "polygon");
}

// Piece k's guessed start: at a line that starts with `polygon`.
const char* guess_start(const char* begin, const char* end, std::size_t size, std::size_t k) {
    return guess_piece_start(begin, end, size, k, starts_polygon);
}

void read_piece(const SourceText& src, const RowMat4& m, const Eigen::Matrix3d& nm,
                const TexGen* gen, Piece& c, std::size_t size,
                const std::atomic<bool>& failed) noexcept {
    try {
        // A vertex takes 16 bytes of text or more (untouched room is address
        // space only).
        if (c.positions.capacity() == 0) c.positions.reserve((size + (size >> 2)) / 16);
        if (c.normal_list.capacity() == 0) c.normal_list.reserve((size + (size >> 2)) / 16);
        const char* const end = src.end();
        const parser::GrammarSource gs{src.begin(), end};
        ast::Primitive prim;
        const bool identity = is_identity(m, nm);
        const char* p = c.start;
        for (std::uint32_t k = 0;; ++k) {
            p = parser::skipper_parser::skip(p, end);
            if (p == end || p >= c.stop) {
                c.landing = p;
                break;
            }
            const char* q = p;
            if (!parser::keyword_parser::match_letters(q, end, "polygon")) {
                ast::PrimitiveKind kind;
                const char* r = p;
                c.unholdable = parser::primitive_parser::read_kind(r, end, kind);
                return;
            }
            // read_body sets the count and the layout words it reads.
            prim.kind = ast::PrimitiveKind::Polygon;
            prim.normal.reset();
            prim.vertex_normals = prim.texcoords = prim.colors = false;
            parser::primitive_parser::read_body(q, end, gs, prim);
            const std::uint32_t n = prim.count.value;
            // The polygon's `normal` or each vertex's: the same arrays. A
            // texgen's coordinates replace given ones.
            TerrainLayout layout{n, prim.vertex_normals || prim.normal, gen || prim.texcoords,
                                 prim.colors};
            // Stopping at this polygon, or among polygons, the commands one
            // by one would not hold either.
            auto stop = [&] {
                c.unholdable = !layout.plain_triangles() || (c.any && !c.layout.plain_triangles());
            };
            if (n != 3 && n != 4) return stop();
            Vec3f pos[4], normal[4], face;
            Vec2f tc[4];
            Vec4f color[4];
            CompactVertices out{pos, layout.normals ? normal : nullptr,
                                layout.texcoords ? tc : nullptr, gen,
                                layout.colors ? color : nullptr};
            const bool faced = n == 4 && !layout.normals;
            if (faced) out.face = &face;
            double off = -1;
            if (!(n == 3 ? compact_triangle(prim, m, nm, identity, out)
                         : compact_quad(prim, m, nm, identity, out, off)))
                return stop();
            if (layout.colors)
                for (std::uint32_t i = 0; i < n; ++i) layout.translucent |= color[i].w() < 1.f;
            if (!c.any) {
                c.any = true;
                c.layout = layout;
                c.first = std::size_t(p - src.begin());
                const std::size_t room = (size + (size >> 2)) / 16;
                if (layout.texcoords && c.texcoords.capacity() == 0) c.texcoords.reserve(room);
                if (layout.colors && c.colors.capacity() == 0) c.colors.reserve(room);
                if (faced && c.faces.capacity() == 0) c.faces.reserve(room / 4);
            } else if (!(layout == c.layout)) {
                return stop();
            }
            if (off >= 0) c.off_plane.push_back({std::size_t(p - src.begin()), off});
            if (faced) c.faces.push_back(face);
            // One at a time: inlined, where a range insert is a call.
            for (std::uint32_t i = 0; i < n; ++i) c.positions.push_back(pos[i]);
            if (layout.normals)
                for (std::uint32_t i = 0; i < n; ++i) c.normal_list.push_back(normal[i]);
            if (layout.texcoords)
                for (std::uint32_t i = 0; i < n; ++i) c.texcoords.push_back(tc[i]);
            if (layout.colors)
                for (std::uint32_t i = 0; i < n; ++i) c.colors.push_back(color[i]);
            p = q;
            if (k % 4096 == 0 && failed.load(std::memory_order_relaxed)) return;
        }
        c.ok = true;
    } catch (...) {
        // A syntax error, or memory: the general reading says which.
    }
}

}  // namespace

bool read_terrain_header(const SourceText& src, std::vector<ast::Command>& header,
                         const char*& from) {
    CommandReader reader(src, src.begin());
    try {
        for (;;) {
            const char* p = reader.skip();
            if (p == src.end()) return false;
            if (starts_polygon(p, src.end())) {
                from = p;
                return true;
            }
            // Another primitive (a long tmesh, say) is not read to be refused.
            const char* q = p;
            ast::PrimitiveKind kind;
            if (parser::primitive_parser::read_kind(q, src.end(), kind)) return false;
            ast::Command cmd;
            const char* start = nullptr;
            if (header.size() == 256 || !reader.next(cmd, start)) return false;
            const bool state = std::visit(
                [](const auto& c) {
                    using T = std::decay_t<decltype(c)>;
                    return std::is_same_v<T, ast::SetColor> ||
                           std::is_same_v<T, ast::DefMaterial> ||
                           std::is_same_v<T, ast::SetMaterial> ||
                           std::is_same_v<T, ast::DefTexture> ||
                           std::is_same_v<T, ast::SetTexture> ||
                           std::is_same_v<T, ast::DefTexEnv> || std::is_same_v<T, ast::SetTexEnv> ||
                           std::is_same_v<T, ast::TexGen> || std::is_same_v<T, ast::DefLight> ||
                           std::is_same_v<T, ast::SetLight> || std::is_same_v<T, ast::DefLModel> ||
                           std::is_same_v<T, ast::SetLModel>;
                },
                cmd);
            if (!state) return false;
            header.push_back(std::move(cmd));
        }
    } catch (const parser::SyntaxError&) {
        return false;
    }
}

bool read_terrain(SourceText& src, const char* from, const RowMat4& m, const Eigen::Matrix3d& nm,
                  const TexGen* gen, Node& node, std::size_t& first, TerrainLayout& layout,
                  std::vector<OffPlane>& off_plane, bool& unholdable) {
    unholdable = false;
    // Pieces of a sixty-fourth of the text, from 256 KiB to 4 MiB; threads
    // for a text of 4 MiB or more.
    const auto text = std::size_t(src.end() - from);
    const std::size_t size = std::clamp(text / 64, std::size_t(256) << 10, std::size_t(4) << 20);
    const std::size_t count = text / size + 1;
    std::vector<Piece> pieces(count);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::atomic<bool> stopped_unholdable{false};  // a piece's `unholdable`
    std::mutex mutex;
    std::condition_variable finished;
    std::vector<bool> done(count, false);
    std::vector<Piece*> spare;  // put together: their arrays to read into again
    auto read_one = [&]() -> bool {
        const std::size_t k = next++;
        if (k >= count) return false;
        Piece& c = pieces[k];
        // Its guessed start and stop, by the thread that reads it (the next
        // piece's start, guessed the same way there): guessing them all first
        // would touch the whole text at once, and the kernel maps the file's
        // pages a large folio at a time, up to 2 MiB each.
        c.start = guess_start(from, src.end(), size, k);
        c.stop = guess_start(from, src.end(), size, k + 1);
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (!spare.empty()) {
                c.swap_arrays(*spare.back());
                spare.pop_back();
            }
        }
        if (!failed) read_piece(src, m, nm, gen, c, size, failed);
        if (!c.ok) {
            if (c.unholdable) stopped_unholdable = true;
            failed = true;
        }
        {
            std::lock_guard<std::mutex> lock(mutex);
            done[k] = true;
        }
        finished.notify_all();
        return true;
    };
    const unsigned cores = std::thread::hardware_concurrency();
    const unsigned helpers =
        text >= (std::size_t(4) << 20) && cores > 1 ? std::min(cores, 4u) - 1 : 0;
    std::vector<std::thread> threads;
    for (unsigned i = 0; i < helpers; ++i) {
        try {
            threads.emplace_back([&] {
                while (read_one()) {}
            });
        } catch (const std::system_error&) {
            break;  // no more threads: this one reads the rest
        }
    }
    struct Join {
        std::vector<std::thread>& threads;
        std::atomic<bool>& failed;
        ~Join() {
            failed = true;  // the others stop early, whatever this one does
            for (std::thread& t : threads) t.join();
        }
    } join{threads, failed};

    bool any = false;
    std::vector<Vec3f> faces;  // the pieces' put together
    // Giving up: whether lowering the commands one by one would give up too
    // (a primitive it never holds found, or polygons it never holds read).
    auto give_up = [&](const Piece* c) {
        unholdable = stopped_unholdable || (any && !layout.plain_triangles()) ||
                     (c && c->any && !c->layout.plain_triangles());
        return false;
    };
    for (std::size_t k = 0; k < count; ++k) {
        // Read pieces while the next one to put together is not read.
        for (;;) {
            {
                std::lock_guard<std::mutex> lock(mutex);
                if (done[k]) break;
            }
            if (!read_one()) {
                std::unique_lock<std::mutex> lock(mutex);
                finished.wait(lock, [&] { return bool(done[k]); });
                break;
            }
        }
        Piece& c = pieces[k];
        if (!c.ok || failed || (k > 0 && pieces[k - 1].landing != c.start)) return give_up(&c);
        if (c.any) {
            if (!any) {
                any = true;
                layout = c.layout;
                first = c.first;
            } else if (!(c.layout == layout)) {
                return give_up(&c);
            }
        }
        node.positions.insert(node.positions.end(), c.positions.begin(), c.positions.end());
        node.normals.insert(node.normals.end(), c.normal_list.begin(), c.normal_list.end());
        node.texcoords.insert(node.texcoords.end(), c.texcoords.begin(), c.texcoords.end());
        node.colors.insert(node.colors.end(), c.colors.begin(), c.colors.end());
        off_plane.insert(off_plane.end(), c.off_plane.begin(), c.off_plane.end());
        c.off_plane = {};
        faces.insert(faces.end(), c.faces.begin(), c.faces.end());
        src.release_before(c.landing);
        c.positions.clear();
        c.normal_list.clear();
        c.faces.clear();
        c.texcoords.clear();
        c.colors.clear();
        std::lock_guard<std::mutex> lock(mutex);
        spare.push_back(&c);
    }
    if (!any || pieces[count - 1].landing != src.end()) return give_up(nullptr);
    if (!faces.empty() && !off_plane.empty()) {
        // Quads without normals, one of them not planar: as the general path
        // lowers them, each vertex with its quad's face normal.
        node.normals.reserve(node.positions.size());
        for (const Vec3f& f : faces) node.normals.insert(node.normals.end(), {f, f, f, f});
    }
    return true;
}

}  // namespace gdl::detail
