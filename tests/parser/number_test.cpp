// White-box check of the number reader (gdl_parser/src/tokens.cpp): the fast
// path for plain decimals must give exactly the double that the general path
// (fast_float, correctly rounded) gives, and leave every other token to it.
#include "tokens.hpp"

#include <catch2/catch.hpp>
#include <fast_float/fast_float.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>

namespace {

// What number_parser::read gives for `text` followed by a blank: the value
// and how many bytes it consumed, or nothing for "not a number".
struct Read {
    bool ok = false;
    double value = 0;
    std::size_t used = 0;
};

// `room` blanks after the token: a number at the end of a text and one
// with more text after it.
Read ours(const std::string& text, std::size_t room = 1) {
    const std::string t = text + std::string(room, ' ');
    const char* p = t.data();
    Read r;
    r.ok = gdl::parser::number_parser::read(p, t.data() + t.size(), r.value);
    r.used = std::size_t(p - t.data());
    return r;
}

Read reference(const std::string& text) {
    const char* first = text.data();
    if (*first == '+') ++first;
    Read r;
    auto [q, ec] = fast_float::from_chars(first, text.data() + text.size(), r.value);
    r.ok = ec == std::errc() && q == text.data() + text.size();
    r.used = text.size();
    return r;
}

std::uint64_t bits(double d) {
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
}

void check_same(const std::string& text) {
    INFO("number: " << text);
    const Read b = reference(text);
    // 64 blanks: far enough from the end for the reading without a bound
    // test at each byte (number_parser::kRoom); 1: the reading near the end.
    for (std::size_t room : {1, 32, 64}) {
        INFO("blanks after it: " << room);
        const Read a = ours(text, room);
        REQUIRE(a.ok == b.ok);
        if (!a.ok) continue;
        CHECK(a.used == b.used);
        CHECK(bits(a.value) == bits(b.value));
    }
}

}  // namespace

TEST_CASE("plain decimals read to the correctly rounded double", "[lexical][numbers]") {
    for (const char* t : {"0",
                          "-0",
                          "+0",
                          "0.0",
                          "-0.0",
                          "1",
                          "-1",
                          "+7",
                          "5.",
                          ".5",
                          "-.5",
                          "+.25",
                          "0.1",
                          "0.2",
                          "0.3",
                          "-4990.00",
                          "7.15",
                          "123456789012345",
                          "999999999999999",
                          "0.000000000000001",
                          "1.00000000000001",
                          "0.1000000000000001",
                          "9007199254740993",
                          "1234567890123456789",
                          "0.1234567890123456789",
                          "00000000000000000001.5",
                          "3.141592653589793238462643383279",
                          "1e5",
                          "2.5E+2",
                          "-0.25e1",
                          "1e-400",
                          "12345678",
                          "1234567.1234567",
                          "1234567.12345678",
                          "0.12345678",
                          "-7.1234567",
                          "99999999.5",
                          "+1234567.7654321"})
        check_same(t);

    // Random decimals of every length around the fast path's 15-digit limit.
    std::mt19937_64 rng(20261213);
    for (int i = 0; i < 200000; ++i) {
        // Runs of up to 19 digits: past the 16 the unrolled reading looks at.
        const int int_digits = int(rng() % (i % 8 ? 12 : 20)),
                  frac_digits = int(rng() % (i % 8 ? 12 : 20));
        std::string t = rng() % 2 ? "-" : "";
        for (int k = 0; k < int_digits; ++k) t += char('0' + rng() % 10);
        if (frac_digits > 0 || int_digits == 0) {
            t += '.';
            for (int k = 0; k < std::max(frac_digits, 1); ++k) t += char('0' + rng() % 10);
        }
        check_same(t);
    }
}

TEST_CASE("the fast path leaves malformed tokens to the general reader", "[lexical][numbers]") {
    for (const char* t : {"", ".", "-", "+", "-.", "+-1", "++1", "--1", "1.5x", "2e", "1..5",
                          "1.2.3", "0x10", "1,5", "12345678901234567x", "-.e5"})
        for (std::size_t room : {1, 32, 64}) CHECK_FALSE(ours(t, room).ok);
}

TEST_CASE("a run of numbers read with the blanks after each, as read then skip would",
          "[lexical][numbers]") {
    // Numbers (and tokens that are not) between every kind of separator,
    // near the text's end and far from it.
    const char* const tokens[] = {"-5000.00", "7.15",  "1", "+.5", "1e5",
                                  "0.0028",   "1.5x",  "-", "1/",  "123456789012345678",
                                  "-0",       "2.5E+2"};
    const char* const blanks[] = {" ", "\n  ", "\t", " /* c */ ", "// line\n", "/**/", "\r\n"};
    std::mt19937_64 rng(20261221);
    for (int round = 0; round < 2000; ++round) {
        std::string text;
        const int n = 1 + int(rng() % 12);
        for (int i = 0; i < n; ++i) {
            text += tokens[rng() % (sizeof tokens / sizeof *tokens)];
            text += blanks[rng() % (sizeof blanks / sizeof *blanks)];
        }
        if (rng() % 2) text += std::string(rng() % 50, ' ');
        INFO("text: " << text);
        const char* const end = text.data() + text.size();
        const char* a = gdl::parser::skipper_parser::skip(text.data(), end);
        const char* b = a;
        for (int i = 0; i < n; ++i) {
            double va = 0, vb = 0;
            const bool ok_a = gdl::parser::number_parser::read_then_skip(a, end, va);
            const bool ok_b = gdl::parser::number_parser::read(b, end, vb);
            REQUIRE(ok_a == ok_b);
            if (!ok_a) break;  // where the error is reported: both at the token
            b = gdl::parser::skipper_parser::skip(b, end);
            REQUIRE(a == b);
            REQUIRE(bits(va) == bits(vb));
        }
        CHECK(a == b);
    }
}

TEST_CASE("a plain decimal read the same whatever bytes follow it", "[lexical][numbers]") {
    // The fast path reads up to 16 bytes of a digit run without a bound
    // test: every byte value just after the digits (it ends the token or
    // spoils it), and high bytes after a blank that ends it, never read into it.
    std::mt19937_64 rng(20261221);
    for (int round = 0; round < 20000; ++round) {
        std::string t = rng() % 3 ? "" : (rng() % 2 ? "-" : "+");
        const int whole = int(rng() % 10), fraction = int(rng() % 10);
        for (int k = 0; k < whole; ++k) t += char('0' + rng() % 10);
        if (rng() % 4) {
            t += '.';
            for (int k = 0; k < fraction; ++k) t += char('0' + rng() % 10);
        }
        const auto after = char(rng() % 256);
        // One byte that spoils the token or goes on with it (a blank ends it,
        // which the reference reading, to the text's end, would not accept).
        if (!gdl::parser::is_space(after)) check_same(t + after);
        std::string noise;
        for (int k = 0; k < 20; ++k) noise += char(0xf0 + rng() % 16);
        const std::string text = t + ' ' + noise + std::string(40, ' ');
        const char* p = text.data();
        double v = 0;
        const bool ok = gdl::parser::number_parser::read(p, text.data() + text.size(), v);
        const Read r = reference(t);
        INFO("number: " << t);
        REQUIRE(ok == r.ok);
        if (ok) {
            CHECK(std::size_t(p - text.data()) == t.size());
            CHECK(bits(v) == bits(r.value));
        }
    }
}
