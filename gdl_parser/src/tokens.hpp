// Token-level parsers of NPSGDL2 (../shared/NPSGDL2.md §1), written as X3
// primitive parsers: the skipper (white space and both comment kinds),
// case-insensitive keywords, numbers, counts, names and file names.
// Numbers: plain decimals by an exact fast path, the rest through fast_float
// (correctly rounded like std::from_chars); both are several times faster
// than strtod, and the vertex lists are most of every file.
#pragma once

#include "ast.hpp"

#include <boost/spirit/home/x3.hpp>

#include <cstdint>
#include <cstring>
#include <string>

namespace gdl::parser {

namespace x3 = boost::spirit::x3;
using ast_count = ast::Count;
using ast_name = ast::Name;
using ast_filename = ast::FileName;

// The source being parsed, reached from the context to turn iterators into
// the byte offsets the AST keeps.
struct GrammarSource {
    const char* begin;
    const char* end;
};
struct source_tag;

// Thrown by the token parsers and the error handler; the driver turns it
// into a diagnostic at that position.
struct SyntaxError {
    const char* at;
    std::string message;
};

// True for the characters that may continue a name ([A-Za-z0-9_.-]).
inline bool is_name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '-';
}
// White space: ' ', \t \n \v \f \r. A table: one load and one test for the
// blanks between a model's millions of numbers.
struct SpaceTable {
    bool space[256] = {};
    constexpr SpaceTable() {
        for (unsigned char c : {' ', '\t', '\n', '\v', '\f', '\r'}) space[c] = true;
    }
};
inline constexpr SpaceTable kSpaces{};
inline bool is_space(char c) { return kSpaces.space[static_cast<unsigned char>(c)]; }
// A token ends at white space, the end of the text, or a comment.
inline bool at_token_end(const char* p, const char* end) {
    return p == end || is_space(*p) || (*p == '/' && p + 1 < end && (p[1] == '/' || p[1] == '*'));
}

struct skipper_parser : x3::parser<skipper_parser> {
    using attribute_type = x3::unused_type;
    static bool const has_attribute = false;
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr&) const {
        const char* p = skip(first, last);
        bool moved = p != first;
        first = p;
        return moved;
    }
    // Skips white space and comments; throws SyntaxError on an unterminated /*.
    // Inline for the blanks between a model's numbers; comments go out of line.
    static const char* skip(const char* p, const char* end) {
        while (p < end && is_space(*p)) ++p;
        // Mostly a number's first byte. end - p, not p + 1: an empty file's
        // text may be (nullptr, nullptr), and nullptr + 1 is undefined (UBSan).
        if (p == end || *p != '/' || end - p < 2 || (p[1] != '/' && p[1] != '*')) return p;
        return skip_comments(p, end);
    }
    static const char* skip_comments(const char* p, const char* end);
};

template <typename Ctx>
std::size_t offset_of(const char* p, Ctx const& ctx) {
    return std::size_t(p - x3::get<source_tag>(ctx).begin);
}

// A keyword, matched case-insensitively and only as a whole word.
struct keyword_parser : x3::parser<keyword_parser> {
    using attribute_type = x3::unused_type;
    static bool const has_attribute = false;
    const char* word;  // lower case
    constexpr explicit keyword_parser(const char* w) : word(w) {}
    static bool match(const char*& p, const char* end, const char* word);
    // match() for a word of lower-case letters only, as the commands' and
    // layout words are: a byte then matches exactly when it or its lower
    // case (c | 0x20, for a letter) is the word's, so sixteen bytes are
    // compared at once where there are that many (a terrain's millions of
    // `polygon` and `vertexnormals`).
    template <std::size_t N>
    static bool match_letters(const char*& p, const char* end, const char (&word)[N]) {
        constexpr std::size_t n = N - 1;
        static_assert(n > 0 && n < 16, "a word of 1 to 15 letters");
        if (end - p < 16) return match(p, end, word);
        char w[16] = {};
        std::memcpy(w, word, n);
        std::uint64_t a0, a1, w0, w1;
        std::memcpy(&a0, p, 8);
        std::memcpy(&a1, p + 8, 8);
        std::memcpy(&w0, w, 8);
        std::memcpy(&w1, w + 8, 8);
        constexpr std::uint64_t kLower = 0x2020202020202020ull;
        constexpr std::uint64_t m0 = n >= 8 ? ~0ull : (std::uint64_t(1) << (8 * n)) - 1;
        constexpr std::uint64_t m1 = n <= 8 ? 0 : (std::uint64_t(1) << (8 * (n - 8))) - 1;
        if ((((a0 | kLower) ^ w0) & m0) | (((a1 | kLower) ^ w1) & m1)) return false;
        if (is_name_char(p[n])) return false;  // n < 16: inside what was read
        p += n;
        return true;
    }
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr&) const {
        x3::skip_over(first, last, ctx);
        return match(first, last, word);
    }
};
constexpr keyword_parser kw(const char* w) { return keyword_parser(w); }

// One of a fixed set of enumerated words, as its lower-case spelling.
struct word_choice_parser : x3::parser<word_choice_parser> {
    using attribute_type = std::string;
    static bool const has_attribute = true;
    const char* words[4];  // lower case; unused slots null
    const char* description;
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, ctx);
        for (const char* w : words)
            if (w && keyword_parser::match(first, last, w)) {
                x3::traits::move_to(std::string(w), attr);
                return true;
            }
        return false;
    }
};

struct number_parser : x3::parser<number_parser> {
    using attribute_type = double;
    static bool const has_attribute = true;
    // Reads a finite C floating-point literal ending at a token boundary.
    // Returns false, consuming nothing, when the token is not a number;
    // throws SyntaxError for NaN, infinity and out-of-range values.
    static bool read(const char*& p, const char* end, double& out) {
        return read_plain(p, end, out) || read_general(p, end, out);
    }
    // The plain decimals that make up nearly all of a model's text
    // ("-4990.00", "7.15", "1"): an optional sign, digits, optionally '.'
    // and digits, then the token's end. With at most 15 significant digits
    // the digits form an integer m < 2^53 and the value is m / 10^k for k <=
    // 15 fraction digits: both are exact doubles, so the one division is
    // correctly rounded (Clinger's fast path), the same double fast_float
    // gives. Anything else (an exponent, more digits, a malformed token)
    // returns false, consuming nothing.
    static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    static bool read_plain(const char*& p, const char* end, double& out) {
        // Away from the text's end, the same reading without a bound test for
        // each byte: a run of digits is looked at 16 bytes at most, unrolled.
        if (end - p >= kRoom) return read_plain_within(p, end, out);
        const char* q = p;
        if (q == end) return false;
        const bool negative = *q == '-';
        if (negative || *q == '+') ++q;
        std::uint64_t m = 0;
        const char* first = q;
        for (; q < end && unsigned(*q - '0') < 10; ++q) m = m * 10 + unsigned(*q - '0');
        std::ptrdiff_t digits = q - first, fraction = 0;
        if (q < end && *q == '.') {
            const char* f = ++q;
            for (; q < end && unsigned(*q - '0') < 10; ++q) m = m * 10 + unsigned(*q - '0');
            fraction = q - f;
            digits += fraction;
        }
        // Up to 15 digits, leading zeros included, keeps m below 10^15 < 2^53.
        if (digits == 0 || digits > 15 || !at_token_end(q, end)) return false;
        const double v = double(m) / kPow10[fraction];
        out = negative ? -v : v;
        p = q;
        return true;
    }
    // read_plain where at least kRoom bytes are left: a sign, 16 digits, a
    // point, 16 digits and the two bytes at_token_end looks at fit.
    static constexpr std::ptrdiff_t kRoom = 40;
    // The digits at q, 16 at most: their count, and their value added to m.
    static int digit_run(const unsigned char* q, std::uint64_t& m) {
        int i = 0;
#pragma GCC unroll 16
        for (; i < 16; ++i) {
            const unsigned d = unsigned(q[i]) - '0';
            if (d >= 10) break;
            m = m * 10 + d;
        }
        return i;
    }
    static bool read_plain_within(const char*& p, const char* end, double& out) {
        const char* t = p;
        double v;
        if (!read_digits_within(t, v) || !at_token_end(t, end)) return false;
        out = v;
        p = t;
        return true;
    }
    // The sign, digits, point and digits of a plain decimal at p, kRoom bytes
    // or more before the text's end, as its value; p then after them, where
    // the caller looks for the token's end.
    static bool read_digits_within(const char*& p, double& out) {
        const auto* q = reinterpret_cast<const unsigned char*>(p);
        const bool negative = *q == '-';
        q += negative | (*q == '+');
        std::uint64_t m = 0;
        const int whole = digit_run(q, m);
        q += whole;
        int fraction = 0;
        if (*q == '.') {
            ++q;
            fraction = digit_run(q, m);
            q += fraction;
        }
        // 16 digits in a run (or more) are more than 15.
        const int digits = whole + fraction;
        if (digits == 0 || digits > 15) return false;
        const double v = double(m) / kPow10[fraction];
        out = negative ? -v : v;
        p = reinterpret_cast<const char*>(q);
        return true;
    }
    // read(), then skipper_parser::skip past what follows: a primitive's run
    // of numbers, where the blank that ends one number is most often all
    // there is before the next.
    static bool read_then_skip(const char*& p, const char* end, double& out) {
        if (end - p >= kRoom) {
            const char* t = p;
            if (read_digits_within(t, out) && is_space(*t)) {  // t < end: within kRoom
                p = skipper_parser::skip(t + 1, end);
                return true;
            }
        }
        if (!read(p, end, out)) return false;
        p = skipper_parser::skip(p, end);
        return true;
    }
    // Every other literal (exponents, long mantissas), through fast_float.
    static bool read_general(const char*& p, const char* end, double& out);
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, ctx);
        double v;
        if (!read(first, last, v)) return false;
        x3::traits::move_to(v, attr);
        return true;
    }
};

// An unsigned decimal integer (a vertex count).
struct count_parser : x3::parser<count_parser> {
    using attribute_type = ast_count;
    static bool const has_attribute = true;
    static bool read(const char*& p, const char* end, std::uint32_t& out) {
        // A terrain's millions of `polygon 3`: one digit, then a blank.
        if (end - p >= 2 && unsigned(*p - '0') < 10 && is_space(p[1])) {
            out = std::uint32_t(*p - '0');
            ++p;
            return true;
        }
        return read_any(p, end, out);
    }
    static bool read_any(const char*& p, const char* end, std::uint32_t& out);
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, ctx);
        const char* start = first;
        ast::Count c;
        if (!read(first, last, c.value)) return false;
        c.id_first = int(offset_of(start, ctx));
        c.id_last = int(offset_of(first, ctx));
        x3::traits::move_to(std::move(c), attr);
        return true;
    }
};

// A name: [A-Za-z_][A-Za-z0-9_.-]*, case-sensitive.
struct name_parser : x3::parser<name_parser> {
    using attribute_type = ast_name;
    static bool const has_attribute = true;
    static bool read(const char*& p, const char* end);
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, ctx);
        const char* start = first;
        if (!read(first, last)) return false;
        ast::Name n;
        n.text.assign(start, first);
        n.id_first = int(offset_of(start, ctx));
        n.id_last = int(offset_of(first, ctx));
        x3::traits::move_to(std::move(n), attr);
        return true;
    }
};

// A file name: "quoted" (no escapes, no line breaks) or a bare token.
struct filename_parser : x3::parser<filename_parser> {
    using attribute_type = ast_filename;
    static bool const has_attribute = true;
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, ctx);
        const char* start = first;
        ast::FileName f;
        if (!read(first, last, f.text, f.quoted)) return false;
        f.id_first = int(offset_of(start, ctx));
        f.id_last = int(offset_of(first, ctx));
        x3::traits::move_to(std::move(f), attr);
        return true;
    }
    static bool read(const char*& p, const char* end, std::string& text, bool& quoted);
};

constexpr number_parser number{};
constexpr count_parser count{};
constexpr name_parser name{};
constexpr filename_parser filename{};

}  // namespace gdl::parser

namespace boost::spirit::x3 {
// What an expectation failure says was expected (x3::what).
#define GDL_TOKEN_INFO(Parser, text)                                              \
    template <>                                                                   \
    struct get_info<gdl::parser::Parser> {                                        \
        using result_type = std::string;                                          \
        std::string operator()(gdl::parser::Parser const&) const { return text; } \
    };
GDL_TOKEN_INFO(number_parser, "a number")
GDL_TOKEN_INFO(count_parser, "a vertex count (an unsigned integer)")
GDL_TOKEN_INFO(name_parser, "a name")
GDL_TOKEN_INFO(filename_parser, "a file name")
#undef GDL_TOKEN_INFO
template <>
struct get_info<gdl::parser::keyword_parser> {
    using result_type = std::string;
    std::string operator()(gdl::parser::keyword_parser const& p) const {
        return std::string("'") + p.word + "'";
    }
};
template <>
struct get_info<gdl::parser::word_choice_parser> {
    using result_type = std::string;
    std::string operator()(gdl::parser::word_choice_parser const& p) const { return p.description; }
};
}  // namespace boost::spirit::x3
