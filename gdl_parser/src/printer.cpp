#include "gdl/printer.hpp"

#include "parse.hpp"
#include "tokens.hpp"

#include <charconv>
#include <cstring>

namespace gdl {

namespace {

using namespace ast;

bool no_newline_yet(const char* b, const char* e) {
    return std::memchr(b, '\n', std::size_t(e - b)) == nullptr;
}

class Printer {
public:
    explicit Printer(const detail::SourceText& src) : src_(src) {}
    std::string out;

    // Copies the comments of [from, to) out, each on its own line; keeps one
    // blank line where the source had one or more.
    void gap(std::size_t from, std::size_t to, bool leading) {
        const char* p = src_.begin() + from;
        const char* end = src_.begin() + to;
        int newlines = 0;
        while (p < end) {
            if (*p == '\n') ++newlines;
            if (parser::is_space(*p)) {
                ++p;
                continue;
            }
            if (*p == '/' && p + 1 < end && (p[1] == '/' || p[1] == '*')) {
                if (newlines >= 2 && !leading && !out.empty()) out += '\n';
                newlines = 0;
                const char* q =
                    p[1] == '/'
                        ? static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)))
                        : std::strstr(p + 2, "*/");
                const char* stop = !q ? end : p[1] == '/' ? q : q + 2;
                std::string c(p, stop);
                while (!c.empty() && (c.back() == '\r' || c.back() == ' ')) c.pop_back();
                // A comment on the line where the previous command ended stays there.
                if (!leading && newlines == 0 && no_newline_yet(src_.begin() + from, p) &&
                    !out.empty() && out.back() == '\n') {
                    out.pop_back();
                    out += "  ";
                } else {
                    indent();
                }
                out += c;
                out += '\n';
                p = stop;
                continue;
            }
            if (*p == '"') {  // a quoted file name may hold "//"
                const char* q =
                    static_cast<const char*>(std::memchr(p + 1, '"', std::size_t(end - p - 1)));
                p = q ? q + 1 : end;
                continue;
            }
            ++p;  // inside a command: a token, not a comment
        }
        if (newlines >= 2 && !leading && !out.empty()) out += '\n';
    }

    void command(const Command& c) {
        std::visit([this](const auto& x) { print(x); }, c);
    }

private:
    const detail::SourceText& src_;
    int depth_ = 0;

    void indent(int extra = 0) { out.append(std::size_t(2 * (depth_ + extra)), ' '); }
    void num(double v) {
        char buf[32];
        auto r = std::to_chars(buf, buf + sizeof buf, v);
        out += ' ';
        out.append(buf, r.ptr);
    }
    void nums(const std::vector<double>& v) {
        for (double d : v) num(d);
    }
    void line(const char* kw) {
        indent();
        out += kw;
    }
    void end_line() { out += '\n'; }
    void name(const Name& n) {
        out += ' ';
        out += n.text;
    }
    void file(const FileName& f) {
        out += ' ';
        // A bare name may hold a '"'; a quoted one cannot.
        if (f.text.find('"') == std::string::npos)
            out += '"' + f.text + '"';
        else
            out += f.text;
    }

    void print(const Primitive& p) {
        static const char* words[] = {"polygon", "tmesh", "qstrip", "line", "closedline"};
        line(words[int(p.kind)]);
        out += ' ' + std::to_string(p.count.value);
        if (p.normal) {
            out += " normal";
            num(p.normal->x), num(p.normal->y), num(p.normal->z);
        }
        if (p.vertex_normals) out += " vertexnormals";
        if (p.texcoords) out += " texcoords";
        if (p.colors) out += " colors";
        end_line();
        const std::uint32_t stride = p.stride();
        std::size_t s = 0;
        for (std::uint32_t v = 0; v <= p.count.value; ++v) {
            while (s < p.swaps.size() && p.swaps[s] == v) {
                indent(1);
                out += "swap\n";
                ++s;
            }
            if (v == p.count.value) break;
            indent(1);
            for (std::uint32_t k = 0; k < stride; ++k) {
                if (k == 3 ||
                    (k > 3 && (k == 3 + (p.vertex_normals ? 3u : 0u) ||
                               k == 3 + (p.vertex_normals ? 3u : 0u) + (p.texcoords ? 2u : 0u))))
                    out += ' ';  // a wider gap between a vertex's fields
                char buf[32];
                auto r = std::to_chars(buf, buf + sizeof buf, p.data[std::size_t(v) * stride + k]);
                if (k) out += ' ';
                out.append(buf, r.ptr);
            }
            end_line();
        }
    }
    void print(const PushMatrix&) {
        line("pushmatrix");
        end_line();
        ++depth_;
    }
    void print(const PopMatrix&) {
        if (depth_ > 0) --depth_;
        line("popmatrix");
        end_line();
    }
    void print(const LocalMatrix&) { line("localmatrix"), end_line(); }
    void print(const Translate& t) { line("translate"), num(t.x), num(t.y), num(t.z), end_line(); }
    void print(const Scale& t) { line("scale"), num(t.x), num(t.y), num(t.z), end_line(); }
    void print(const Rotate& r) {
        line("rotate");
        num(r.angle);
        out += ' ';
        out += char(r.axis);
        end_line();
    }
    void print(const LoadMatrix& m) {
        line("loadmatrix");
        end_line();
        for (int r = 0; r < 4; ++r) {
            indent(1);
            for (int k = 0; k < 4; ++k) {
                char buf[32];
                auto e = std::to_chars(buf, buf + sizeof buf, m.m[std::size_t(4 * r + k)]);
                if (k) out += ' ';
                out.append(buf, e.ptr);
            }
            end_line();
        }
    }
    void print(const SetColor& c) {
        line("setcolor"), num(c.r), num(c.g), num(c.b);
        if (c.alpha) num(*c.alpha);
        end_line();
    }
    void print(const DefMaterial& d) {
        static const char* words[] = {"emission", "ambient",   "diffuse",
                                      "specular", "shininess", "alpha"};
        line("defmaterial"), name(d.name), end_line();
        for (const auto& p : d.props)
            indent(1), out += words[int(p.key)], nums(p.values), end_line();
        line("defend"), end_line();
    }
    void print(const SetMaterial& s) { line("setmaterial"), name(s.name), end_line(); }
    void print(const DefTexture& d) {
        static const char* words[] = {"minfilter", "magfilter", "wrap", "wraps", "wrapt"};
        line("deftexture"), name(d.name), file(d.file), end_line();
        for (const auto& p : d.props)
            indent(1), out += std::string(words[int(p.key)]) + ' ' + p.value, end_line();
        line("defend"), end_line();
    }
    void print(const SetTexture& s) { line("settexture"), name(s.name), end_line(); }
    void print(const DefTexEnv& d) {
        line("deftexenv"), name(d.name), out += ' ' + d.mode;
        if (!d.color.empty()) out += " color", nums(d.color);
        end_line();
        line("defend"), end_line();
    }
    void print(const SetTexEnv& s) { line("settexenv"), name(s.name), end_line(); }
    void print(const TexGen& g) {
        static const char* words[] = {"linear", "contour", "spheremap", "off"};
        line("texgen"), out += ' ', out += words[int(g.kind)];
        if (!g.planes.empty()) {
            for (int i = 0; i < 4; ++i) num(g.planes[std::size_t(i)]);
            out += ' ';
            for (int i = 4; i < 8; ++i) num(g.planes[std::size_t(i)]);
        }
        end_line();
    }
    void print(const LoadUnit& u) { line("loadunit"), file(u.file), end_line(); }
    void print(const Bounds& b) {
        line("bounds"), num(b.x0), num(b.y0), num(b.z0), out += ' ', num(b.x1), num(b.y1),
            num(b.z1);
        end_line();
    }
    void print(const Origin& o) { line("origin"), num(o.x), num(o.y), num(o.z), end_line(); }
    void print(const DefLight& d) {
        static const char* words[] = {"lcolor", "position", "spotdirection", "spotlight"};
        line("deflight"), name(d.name), end_line();
        for (const auto& p : d.props)
            indent(1), out += words[int(p.key)], nums(p.values), end_line();
        line("defend"), end_line();
    }
    void print(const SetLight& s) { line("setlight"), name(s.name), end_line(); }
    void print(const DefLModel& d) {
        static const char* words[] = {"ambient", "localviewer", "twoside", "attenuation"};
        line("deflmodel"), name(d.name), end_line();
        for (const auto& p : d.props)
            indent(1), out += words[int(p.key)], nums(p.values), end_line();
        line("defend"), end_line();
    }
    void print(const SetLModel& s) { line("setlmodel"), name(s.name), end_line(); }
    void print(const BeginDecal&) {
        line("begindecal"), end_line();
        ++depth_;
    }
    void print(const EndDecal&) {
        if (depth_ > 0) --depth_;
        line("enddecal"), end_line();
    }
};

std::string format_source(detail::SourceText& src) {
    Printer pr(src);
    std::size_t last = 0;
    bool first = true;
    detail::parse_commands(src, [&](Command& c) {
        std::size_t b = std::visit([](const auto& x) { return std::size_t(x.id_first); }, c);
        std::size_t e = std::visit([](const auto& x) { return std::size_t(x.id_last); }, c);
        pr.gap(last, b, first);
        pr.gap(b, e, true);  // comments inside the command go before it
        pr.command(c);
        last = e;
        first = false;
    });
    pr.gap(last, src.size(), false);
    while (pr.out.size() >= 2 && pr.out[pr.out.size() - 1] == '\n' &&
           pr.out[pr.out.size() - 2] == '\n')
        pr.out.pop_back();
    return pr.out;
}

}  // namespace

std::string format_gdl(std::string_view text, const std::string& name) {
    auto src = detail::SourceText::from_memory(text, name);
    return format_source(src);
}

std::string format_gdl_file(const std::string& path) {
    auto src = detail::SourceText::open(path, std::size_t(1) << 31);
    return format_source(src);
}

}  // namespace gdl
