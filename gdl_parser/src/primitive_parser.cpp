#include "primitive_parser.hpp"

#include "source.hpp"

#include <algorithm>

namespace gdl::parser {

namespace {

[[noreturn]] void expected(const char* at, const char* end, const std::string& what) {
    throw SyntaxError{at, "expected " + what + ", found " + detail::describe_token(at, end)};
}

void read_numbers(const char*& p, const char* end, double* out, int n, const char* what) {
    for (int i = 0; i < n; ++i) {
        p = skipper_parser::skip(p, end);
        if (!number_parser::read(p, end, out[i])) expected(p, end, what);
    }
}

}  // namespace

bool primitive_parser::read_kind(const char*& p, const char* end, ast::PrimitiveKind& kind) {
    using K = ast::PrimitiveKind;
    if (p == end) return false;
    // Each kind's word has a first letter of its own.
    auto is = [&](auto& word, K k) {
        if (!keyword_parser::match_letters(p, end, word)) return false;
        kind = k;
        return true;
    };
    switch (*p | 0x20) {
    case 'p': return is("polygon", K::Polygon);
    case 't': return is("tmesh", K::TMesh);
    case 'q': return is("qstrip", K::QStrip);
    case 'l': return is("line", K::Line);
    case 'c': return is("closedline", K::ClosedLine);
    default: return false;
    }
}

void primitive_parser::read_body(const char*& p, const char* end, const GrammarSource& src,
                                 ast::Primitive& prim) {
    // For the messages only: not looked up for each of millions of polygons.
    auto word = [&prim] { return ast::kind_word(prim.kind); };
    p = skipper_parser::skip(p, end);
    const char* count_at = p;
    if (!count_parser::read(p, end, prim.count.value))
        expected(p, end,
                 std::string("a vertex count (an unsigned integer) after '") + word() + "'");
    prim.count.id_first = int(count_at - src.begin);
    prim.count.id_last = int(p - src.begin);

    // Layout words, in any order, each at most once.
    for (;;) {
        p = skipper_parser::skip(p, end);
        // Mostly the first vertex's number: no word to try.
        if (p == end || unsigned((*p | 0x20) - 'a') >= 26) break;
        const char* at = p;
        auto once = [&](bool& flag, const char* w) {
            if (flag) throw SyntaxError{at, std::string("'") + w + "' given twice"};
            flag = true;
        };
        if (keyword_parser::match_letters(p, end, "normal")) {
            if (prim.normal) throw SyntaxError{at, "'normal' given twice"};
            double n[3];
            read_numbers(p, end, n, 3, "a number (the normal's components)");
            prim.normal = ast::Vec3{n[0], n[1], n[2]};
        } else if (keyword_parser::match_letters(p, end, "vertexnormals")) {
            once(prim.vertex_normals, "vertexnormals");
        } else if (keyword_parser::match_letters(p, end, "texcoords")) {
            once(prim.texcoords, "texcoords");
        } else if (keyword_parser::match_letters(p, end, "colors")) {
            once(prim.colors, "colors");
        } else {
            break;
        }
    }

    // Refuse counts the rest of the file cannot hold before allocating for
    // them: every number takes at least two bytes ("0 ").
    const std::uint32_t n = prim.count.value;
    const std::uint32_t stride = prim.stride();
    const std::uint64_t numbers = std::uint64_t(n) * stride;
    const std::uint64_t room = std::uint64_t(end - p) / 2 + 1;
    if (numbers > room)
        throw SyntaxError{count_at, "vertex count " + std::to_string(n) + " needs " +
                                        std::to_string(numbers) + " numbers, more than the " +
                                        std::to_string(end - p) + " bytes left in the file hold"};
    prim.data.resize(std::size_t(numbers), boost::container::default_init);  // all read below

    double* out = prim.data.data();
    auto missing = [&](const char* at, std::uint32_t v) {
        expected(at, end,
                 "a number (vertex " + std::to_string(v + 1) + " of " + std::to_string(n) +
                     " of the " + word() + ")");
    };
    if (prim.kind != ast::PrimitiveKind::TMesh) {
        // The numbers in a row, in one loop, the position in a register; p
        // ends after the last (the primitive's end), not the blanks after it.
        if (numbers == 0) return;
        const char* q = skipper_parser::skip(p, end);
        double* const last = out + numbers - 1;
        double* o = out;
        for (; o != last; ++o)
            if (!number_parser::read_then_skip(q, end, *o))
                missing(q, std::uint32_t(std::size_t(o - out) / stride));
        if (!number_parser::read(q, end, *o))
            missing(q, std::uint32_t(std::size_t(o - out) / stride));
        p = q;
        return;
    }
    // A tmesh: `swap` before any vertex, and after the last.
    for (std::uint32_t v = 0; v < n; ++v) {
        p = skipper_parser::skip(p, end);
        while (keyword_parser::match(p, end, "swap")) {
            prim.swaps.push_back(v);
            p = skipper_parser::skip(p, end);
        }
        for (std::uint32_t k = 0; k < stride; ++k) {
            if (k) p = skipper_parser::skip(p, end);
            if (!number_parser::read(p, end, *out++)) missing(p, v);
        }
    }
    for (;;) {
        const char* q = skipper_parser::skip(p, end);
        if (!keyword_parser::match(q, end, "swap")) break;
        prim.swaps.push_back(n);
        p = q;
    }
}

bool rotate_args_parser::read(const char*& p, const char* end, ast::Rotate& r) {
    auto read_axis = [&](const char*& q) {
        for (auto [w, a] : {std::pair{"x", ast::Axis::X}, {"y", ast::Axis::Y}, {"z", ast::Axis::Z}})
            if (keyword_parser::match(q, end, w)) {
                r.axis = a;
                return true;
            }
        return false;
    };
    const char* q = skipper_parser::skip(p, end);
    if (number_parser::read(q, end, r.angle)) {
        q = skipper_parser::skip(q, end);
        if (!read_axis(q)) expected(q, end, "an axis (x, y or z)");
    } else if (read_axis(q)) {
        q = skipper_parser::skip(q, end);
        if (!number_parser::read(q, end, r.angle)) expected(q, end, "an angle (a number)");
    } else {
        return false;
    }
    p = q;
    return true;
}

}  // namespace gdl::parser
