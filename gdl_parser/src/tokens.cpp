#include "tokens.hpp"

#include <fast_float/fast_float.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace gdl::parser {

const char* skipper_parser::skip_comments(const char* p, const char* end) {
    for (;;) {
        while (p < end && is_space(*p)) ++p;
        if (end - p < 2 || *p != '/') return p;
        if (p[1] == '/') {
            const void* nl = std::memchr(p, '\n', std::size_t(end - p));
            p = nl ? static_cast<const char*>(nl) + 1 : end;
        } else if (p[1] == '*') {
            const char* q = p + 2;
            for (;;) {
                const void* star = std::memchr(q, '*', std::size_t(end - q));
                if (!star) throw SyntaxError{p, "unterminated comment: '/*' has no '*/'"};
                q = static_cast<const char*>(star) + 1;
                if (q < end && *q == '/') break;
            }
            p = q + 1;
        } else {
            return p;
        }
    }
}

bool keyword_parser::match(const char*& p, const char* end, const char* word) {
    const char* q = p;
    for (const char* w = word; *w; ++w, ++q) {
        if (q == end) return false;
        char c = *q;
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
        if (c != *w) return false;
    }
    if (q != end && is_name_char(*q)) return false;
    p = q;
    return true;
}

namespace {
bool equals_nocase(const char* b, const char* e, const char* word) {
    std::size_t n = std::strlen(word);
    if (std::size_t(e - b) != n) return false;
    for (std::size_t i = 0; i < n; ++i) {
        char c = b[i];
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
        if (c != word[i]) return false;
    }
    return true;
}
}  // namespace

bool number_parser::read_general(const char*& p, const char* end, double& out) {
    const char* b = p;
    if (b == end) return false;
    const char* digits = b;
    if (*digits == '+' || *digits == '-') ++digits;
    if (digits == end) return false;
    if (!((*digits >= '0' && *digits <= '9') || *digits == '.')) {
        // NaN and infinity are not numbers of this format; say so plainly.
        const char* e = digits;
        while (e < end && !at_token_end(e, end)) ++e;
        if (equals_nocase(digits, e, "nan") || equals_nocase(digits, e, "inf") ||
            equals_nocase(digits, e, "infinity"))
            throw SyntaxError{b, "NaN and infinity are not allowed; expected a finite number"};
        return false;
    }
    // from_chars takes no leading '+'; C literals may have one.
    const char* first = *b == '+' ? b + 1 : b;
    if (*first == '+' || (*b == '+' && *first == '-')) return false;
    // fast_float (Debian's libfast-float-dev): correctly rounded like
    // std::from_chars, several times faster on the long runs of vertex
    // coordinates that dominate model files. Overflow reads as infinity and
    // underflow as zero (as C's strtod does); infinity is an error below.
    auto [q, ec] = fast_float::from_chars(first, end, out, fast_float::chars_format::general);
    if (q == first || ec != std::errc()) return false;
    if (!at_token_end(q, end)) return false;  // e.g. "1.5x", "0x10"
    if (std::isinf(out)) throw SyntaxError{b, "number out of range: " + std::string(b, q)};
    if (!std::isfinite(out)) throw SyntaxError{b, "number out of range"};
    p = q;
    return true;
}

bool count_parser::read_any(const char*& p, const char* end, std::uint32_t& out) {
    const char* q = p;
    std::uint64_t v = 0;
    while (q < end && *q >= '0' && *q <= '9') {
        v = v * 10 + std::uint64_t(*q - '0');
        if (v > 0xffffffffu) {
            const char* e = q;
            while (e < end && *e >= '0' && *e <= '9') ++e;
            throw SyntaxError{
                p, "vertex count " + std::string(p, e) + " is too large (at most 4294967295)"};
        }
        ++q;
    }
    if (q == p || !at_token_end(q, end)) return false;
    out = std::uint32_t(v);
    p = q;
    return true;
}

bool name_parser::read(const char*& p, const char* end) {
    const char* q = p;
    if (q == end) return false;
    char c = *q;
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_')) return false;
    ++q;
    while (q < end && is_name_char(*q)) ++q;
    if (!at_token_end(q, end)) return false;
    p = q;
    return true;
}

bool filename_parser::read(const char*& p, const char* end, std::string& text, bool& quoted) {
    const char* q = p;
    if (q == end) return false;
    if (*q == '"') {
        const char* b = ++q;
        while (q < end && *q != '"') {
            if (*q == '\n' || *q == '\r')
                throw SyntaxError{p, "unterminated file name: a quoted name ends at its line"};
            ++q;
        }
        if (q == end) throw SyntaxError{p, "unterminated file name: missing '\"'"};
        if (q == b) throw SyntaxError{p, "empty file name"};
        text.assign(b, q);
        quoted = true;
        p = q + 1;
        return true;
    }
    const char* b = q;
    while (q < end && !is_space(*q)) ++q;
    text.assign(b, q);
    quoted = false;
    p = q;
    return true;
}

}  // namespace gdl::parser
