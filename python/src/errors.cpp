// aquasim.Error: a bad world or assembly, with the command line's message.
#include "bindings.hpp"

#include "gdl/diagnostics.hpp"

#include <cctype>

namespace aquasim {
namespace {

// Owned by the module (its attribute Error); never released, so that no
// Python object is destroyed after the interpreter at exit.
PyObject* error_type = nullptr;

std::string without_final_newline(std::string s) {
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
}

}  // namespace

std::string as_keywords(std::string message) {
    // "--world-unit" is the keyword world_unit: the dashes inside an option's
    // name are underscores.
    for (std::size_t at; (at = message.find("--")) != std::string::npos;) {
        message.erase(at, 2);
        for (; at < message.size() &&
               (std::isalnum(static_cast<unsigned char>(message[at])) || message[at] == '-');
             ++at)
            if (message[at] == '-') message[at] = '_';
    }
    return message;
}

void bind_errors(py::module_& m) {
    py::exception<gdl::Error> error(m, "Error");
    error.doc() =
        "A world or assembly that cannot be loaded, or no ground under the robot's start. The "
        "message is the command line's: file:line:col: error: ... with the source line and a "
        "caret for a diagnosed file. file, line and column name the place (None when the error "
        "has none).";
    error.attr("file") = py::none();
    error.attr("line") = py::none();
    error.attr("column") = py::none();
    error_type = error.ptr();
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const gdl::ParseError& e) {
            py::object instance =
                py::reinterpret_borrow<py::object>(error_type)(without_final_newline(e.what()));
            instance.attr("file") = e.file();
            // Line 0: a diagnostic of the whole file (it cannot be opened).
            instance.attr("line") = e.line() ? py::int_(e.line()) : py::object(py::none());
            instance.attr("column") = e.line() ? py::int_(e.column()) : py::object(py::none());
            PyErr_SetObject(error_type, instance.ptr());
        } catch (const gdl::Error& e) {
            PyErr_SetString(error_type, without_final_newline(e.what()).c_str());
        }
    });
}

}  // namespace aquasim
