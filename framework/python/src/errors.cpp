// The C++ errors of the framework as Python exceptions: one class per C++ class, the same hierarchy under
// stride.Error, the same message (`file:line: element path: detail`).
#include "bindings.hpp"

#include <stride/core/errors.hpp>

namespace stride::python {

namespace {

/// The Python classes, created once in bindErrors (pybind11's exception objects live for the process).
struct ErrorClasses {
  PyObject* error = nullptr;
  PyObject* config = nullptr;
  PyObject* plugin = nullptr;
  PyObject* library_not_found = nullptr;
  PyObject* library_load = nullptr;
  PyObject* not_a_plugin = nullptr;
  PyObject* abi_mismatch = nullptr;
  PyObject* unknown_type = nullptr;
  PyObject* construction = nullptr;
};
ErrorClasses classes;

PyObject* newClass(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("stride.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!cls) throw py::error_already_set();
  m.add_object(name, py::handle(cls));
  return cls;
}

/// Raises `cls` with the C++ message and the parts of its location as attributes.
void raise(PyObject* cls, const core::Error& e) {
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
  classes.error = newClass(m, "Error", PyExc_RuntimeError,
                           "Base of every Stride error. str(e) is the full message 'file:line: element path: detail';\n"
                           "the attributes file, line (0 = unknown), path (element path) and detail hold its parts.");
  classes.config = newClass(m, "ConfigError", classes.error,
                            "An error in a configuration file or in a value given through the API; kind names the\n"
                            "cause (e.g. 'unknown parameter', 'wrong type', 'unknown frame').");
  classes.plugin = newClass(m, "PluginError", classes.error, "Finding, loading or using a plugin library failed.");
  classes.library_not_found =
      newClass(m, "LibraryNotFoundError", classes.plugin, "No file for a plugin library was found (the message lists the paths tried).");
  classes.library_load = newClass(m, "LibraryLoadError", classes.plugin, "dlopen() refused a plugin library (the loader's text in the message).");
  classes.not_a_plugin = newClass(m, "NotAPluginError", classes.plugin, "The library loaded but has no Stride entry point.");
  classes.abi_mismatch = newClass(m, "AbiMismatchError", classes.plugin, "The library was built against an incompatible framework ABI.");
  classes.unknown_type = newClass(m, "UnknownTypeError", classes.plugin, "A term or component type that no loaded library provides.");
  classes.construction = newClass(m, "ConstructionError", classes.plugin, "A plugin's constructor threw (its message is included).");

  // Most derived first. Registered globally: stride._sim's functions throw the same C++ errors.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::ConfigError& e) {
      raise(classes.config, e);
    } catch (const core::LibraryNotFoundError& e) {
      raise(classes.library_not_found, e);
    } catch (const core::LibraryLoadError& e) {
      raise(classes.library_load, e);
    } catch (const core::NotAPluginError& e) {
      raise(classes.not_a_plugin, e);
    } catch (const core::AbiMismatchError& e) {
      raise(classes.abi_mismatch, e);
    } catch (const core::UnknownTypeError& e) {
      raise(classes.unknown_type, e);
    } catch (const core::ConstructionError& e) {
      raise(classes.construction, e);
    } catch (const core::PluginError& e) {
      raise(classes.plugin, e);
    } catch (const core::Error& e) {
      raise(classes.error, e);
    }
  });
}

}  // namespace stride::python
