// The C++ errors of the framework as Python exceptions: one class per C++ class, the same hierarchy under
// stride.Error, the same message (`file:line: element path: detail`).
#include "bindings.hpp"

#include <stride/core/errors.hpp>

#include <vector>

namespace stride::python {

namespace {

/// One Python class for one C++ error class.
struct ErrorClass {
  const char* name;
  int base;  ///< index of the base class in the table, -1: RuntimeError
  const char* doc;
  bool (*is)(const core::Error&);
  PyObject* cls = nullptr;  ///< created once in bindErrors, kept for the process
};

template <class T>
bool is(const core::Error& e) {
  return dynamic_cast<const T*>(&e) != nullptr;
}

/// Bases before the classes derived from them.
std::vector<ErrorClass> table = {
    {"Error", -1,
     "Base of every Stride error. str(e) is the full message 'file:line: element path: detail';\n"
     "the attributes file, line (0 = unknown), path (element path) and detail hold its parts.",
     [](const core::Error&) { return true; }},
    {"ConfigError", 0,
     "An error in a configuration file or in a value given through the API; kind names the\n"
     "cause (e.g. 'unknown parameter', 'wrong type', 'unknown frame').",
     &is<core::ConfigError>},
    {"PluginError", 0, "Finding, loading or using a plugin library failed.", &is<core::PluginError>},
    {"LibraryNotFoundError", 2, "No file for a plugin library was found (the message lists the paths tried).",
     &is<core::LibraryNotFoundError>},
    {"LibraryLoadError", 2, "dlopen() refused a plugin library (the loader's text in the message).",
     &is<core::LibraryLoadError>},
    {"NotAPluginError", 2, "The library loaded but has no Stride entry point.", &is<core::NotAPluginError>},
    {"AbiMismatchError", 2, "The library was built against an incompatible framework ABI.", &is<core::AbiMismatchError>},
    {"UnknownTypeError", 2, "A term or component type that no loaded library provides.", &is<core::UnknownTypeError>},
    {"ConstructionError", 2, "A plugin's constructor threw (its message is included).", &is<core::ConstructionError>},
};

/// Raises the most derived class of `e` with the C++ message and the parts of its location as attributes.
void raise(const core::Error& e) {
  PyObject* cls = table.front().cls;
  for (auto it = table.rbegin(); it != table.rend(); ++it)
    if (it->is(e)) {
      cls = it->cls;
      break;
    }
  py::object exc = py::reinterpret_steal<py::object>(PyObject_CallFunction(cls, "s", e.what()));
  if (!exc) throw py::error_already_set();
  exc.attr("file") = e.where().file;
  exc.attr("line") = e.where().line;
  exc.attr("path") = e.where().path;
  exc.attr("detail") = e.detail();
  if (const auto* c = dynamic_cast<const core::ConfigError*>(&e)) exc.attr("kind") = core::toString(c->kind());
  PyErr_SetObject(cls, exc.ptr());
}

}  // namespace

void bindErrors(py::module_& m) {
  for (ErrorClass& c : table) {
    const std::string qualified = std::string("stride.") + c.name;
    PyObject* base = c.base < 0 ? PyExc_RuntimeError : table[static_cast<std::size_t>(c.base)].cls;
    c.cls = PyErr_NewExceptionWithDoc(qualified.c_str(), c.doc, base, nullptr);
    if (!c.cls) throw py::error_already_set();
    m.add_object(c.name, py::handle(c.cls));
  }
  // Registered globally: stride._sim's functions throw the same C++ errors.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::Error& e) {
      raise(e);
    }
  });
}

}  // namespace stride::python
