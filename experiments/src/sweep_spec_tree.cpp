#include "sweep_spec_tree.hpp"

#include "gdl/diagnostics.hpp"

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <charconv>
#include <fstream>
#include <iterator>
#include <sstream>

namespace gdl::experiments::spec {

const Node* Node::find(const std::string& key) const {
    for (const Member& m : members)
        if (m.key == key) return &m.value;
    return nullptr;
}

std::string Node::name_of(Kind k) {
    switch (k) {
    case Kind::table: return "a table";
    case Kind::array: return "a list";
    case Kind::string: return "a string";
    case Kind::integer: return "an integer";
    case Kind::real: return "a number";
    case Kind::boolean: return "a boolean";
    default: return "a date or time";
    }
}

std::string canonical_number(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

namespace {

ParseError syntax_error(const std::string& path, std::uint32_t line, std::uint32_t column,
                        const std::string& message, const std::string& text) {
    Diagnostic d;
    d.file = path;
    d.line = line;
    d.column = column;
    d.message = message;
    std::istringstream in(text);
    std::string s;
    for (std::uint32_t i = 0; i < line && std::getline(in, s); ++i) {}
    d.source_line = s;
    d.caret = column;
    return ParseError(std::move(d));
}

// ---- TOML ----------------------------------------------------------------

Node from_toml(const toml::node& n) {
    Node out;
    out.line = n.source().begin.line;
    out.column = n.source().begin.column;
    if (const toml::table* t = n.as_table()) {
        out.kind = Node::Kind::table;
        for (auto&& [k, v] : *t) {
            Member m;
            m.key = std::string(k.str());
            m.line = k.source().begin.line;
            m.column = k.source().begin.column;
            m.value = from_toml(v);
            out.members.push_back(std::move(m));
        }
    } else if (const toml::array* a = n.as_array()) {
        out.kind = Node::Kind::array;
        for (const toml::node& e : *a) out.items.push_back(from_toml(e));
    } else if (auto s = n.value_exact<std::string>()) {
        out.kind = Node::Kind::string;
        out.text = *s;
    } else if (auto i = n.value_exact<std::int64_t>()) {
        out.kind = Node::Kind::integer;
        out.integer = *i;
        out.number = static_cast<double>(*i);
        out.text = std::to_string(*i);
    } else if (auto d = n.value_exact<double>()) {
        out.kind = Node::Kind::real;
        out.number = *d;
        out.text = canonical_number(*d);
    } else if (auto b = n.value_exact<bool>()) {
        out.kind = Node::Kind::boolean;
        out.boolean = *b;
        out.text = *b ? "true" : "false";
    }
    return out;
}

Node read_toml(const std::string& path, const std::string& text) {
    try {
        toml::table t = toml::parse(text, path);
        Node root = from_toml(t);
        root.line = 1;
        return root;
    } catch (const toml::parse_error& e) {
        throw syntax_error(path, e.source().begin.line, e.source().begin.column,
                           std::string(e.description()), text);
    }
}

// ---- JSON ----------------------------------------------------------------

// An input iterator that counts the lines and columns the JSON lexer has
// consumed, so each SAX event knows where the token it reports ends.
struct CountingIterator {
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;
    const char* p = nullptr;
    struct Position {
        std::uint32_t line = 1, column = 0, previous_line_columns = 0;
        char last = 0;
    };
    Position* at = nullptr;
    reference operator*() const { return *p; }
    CountingIterator& operator++() {
        at->last = *p;
        if (*p == '\n') {
            ++at->line;
            at->previous_line_columns = at->column;
            at->column = 0;
        } else {
            ++at->column;
        }
        ++p;
        return *this;
    }
    bool operator==(const CountingIterator& o) const { return p == o.p; }
    bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

class JsonBuilder : public nlohmann::json_sax<nlohmann::json> {
public:
    CountingIterator::Position at;
    Node root;
    std::string error;
    std::uint32_t error_line = 0, error_column = 0;

    bool null() override { return add(make(Node::Kind::other, false, 4)); }
    bool boolean(bool v) override {
        Node n = make(Node::Kind::boolean, false, v ? 4 : 5);
        n.boolean = v;
        n.text = v ? "true" : "false";
        return add(std::move(n));
    }
    bool number_integer(number_integer_t v) override { return integer(v); }
    bool number_unsigned(number_unsigned_t v) override {
        return integer(static_cast<std::int64_t>(v));
    }
    bool number_float(number_float_t v, const string_t& raw) override {
        Node n = make(Node::Kind::real, true, raw.size());
        n.number = v;
        n.text = canonical_number(v);
        return add(std::move(n));
    }
    bool string(string_t& v) override {
        Node n = make(Node::Kind::string, false, v.size() + 2);
        n.text = v;
        return add(std::move(n));
    }
    bool binary(binary_t&) override { return add(make(Node::Kind::other, false)); }
    bool start_object(std::size_t) override { return open(Node::Kind::table); }
    bool key(string_t& k) override {
        Member m;
        m.key = k;
        m.line = at.line;
        m.column =
            at.column >= k.size() + 2 ? at.column - static_cast<std::uint32_t>(k.size()) - 1 : 0;
        stack_.back()->members.push_back(std::move(m));
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(Node::Kind::array); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&,
                     const nlohmann::detail::exception& e) override {
        error = e.what();
        // nlohmann's message: "[json.exception.parse_error.101] parse error at
        // line 3, column 5: syntax error ..."; keep what follows the position.
        auto colon = error.find(": ");
        if (colon != std::string::npos) error = error.substr(colon + 2);
        error_line = at.line;
        error_column = at.column;
        return false;
    }

private:
    std::vector<Node*> stack_;

    // A token of `length` characters ends where the lexer is; a number's
    // lexer reads one character past it, and if that was a line break, the
    // number stood at the end of the line before. (A string's length in the
    // file is taken as its value's plus the quotes: escapes shift the caret.)
    Node make(Node::Kind k, bool lookahead, std::size_t length = 1) const {
        Node n;
        n.kind = k;
        bool back = lookahead && at.last == '\n';
        n.line = back ? at.line - 1 : at.line;
        std::uint32_t end = back ? at.previous_line_columns : at.column - (lookahead ? 1 : 0);
        n.column = end >= length ? end - static_cast<std::uint32_t>(length) + 1 : 0;
        return n;
    }
    bool integer(std::int64_t v) {
        Node n = make(Node::Kind::integer, true, std::to_string(v).size());
        n.integer = v;
        n.number = static_cast<double>(v);
        n.text = std::to_string(v);
        return add(std::move(n));
    }
    Node* slot() {
        if (stack_.empty()) return &root;
        Node* top = stack_.back();
        if (top->kind == Node::Kind::array) {
            top->items.emplace_back();
            return &top->items.back();
        }
        return &top->members.back().value;
    }
    bool add(Node n) {
        *slot() = std::move(n);
        return true;
    }
    bool open(Node::Kind k) {
        Node* n = slot();
        *n = make(k, false);
        stack_.push_back(n);
        return true;
    }
    bool close() {
        stack_.pop_back();
        return true;
    }
};

Node read_json(const std::string& path, const std::string& text) {
    JsonBuilder b;
    CountingIterator first{text.data(), &b.at};
    CountingIterator last{text.data() + text.size(), &b.at};
    bool ok = nlohmann::json::sax_parse(first, last, &b);
    if (!ok) throw syntax_error(path, b.error_line, b.error_column, b.error, text);
    if (b.root.kind != Node::Kind::table)
        throw syntax_error(path, 1, 1, "a sweep spec is a JSON object", text);
    return std::move(b.root);
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

Node read_spec_file(const std::string& path, std::string* text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": error: cannot read the sweep spec");
    std::ostringstream s;
    s << in.rdbuf();
    *text = s.str();
    return ends_with(path, ".json") ? read_json(path, *text) : read_toml(path, *text);
}

}  // namespace gdl::experiments::spec
