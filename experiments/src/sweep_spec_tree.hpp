// A sweep spec as a tree of values that each remember their source line, read
// from TOML (toml++) or JSON (nlohmann's SAX parser), so one validation
// (sweep_spec.cpp) reports every mistake at its line whichever format the
// researcher wrote.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gdl::experiments::spec {

struct Member;

struct Node {
    enum class Kind { table, array, string, integer, real, boolean, other };
    Kind kind = Kind::other;
    std::uint32_t line = 0, column = 0;  // 1-based; column 0 when unknown
    std::string text;                    // a string's value; a number's canonical text
    double number = 0;                   // integer and real
    std::int64_t integer = 0;            // integer
    bool boolean = false;
    std::vector<Member> members;  // table, in the file's order
    std::vector<Node> items;      // array

    bool is_number() const { return kind == Kind::integer || kind == Kind::real; }
    const Node* find(const std::string& key) const;
    std::string kind_name() const { return name_of(kind); }
    static std::string name_of(Kind k);  // "a string", "a table", ... for messages
};

struct Member {
    std::string key;
    std::uint32_t line = 0, column = 0;  // of the key
    Node value;
};

// The whole file as a table. Throws gdl::ParseError (file:line:col) for a
// syntax error, gdl::Error when it cannot be read. `.json` is read as JSON,
// anything else as TOML.
Node read_spec_file(const std::string& path, std::string* text);

// Shortest text that reads back as the same double ("0.6", "8", "1e-05").
std::string canonical_number(double v);

}  // namespace gdl::experiments::spec
