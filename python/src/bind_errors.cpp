// Python exceptions for the library's errors: InputError -> ValueError, SolveError -> RuntimeError.
#include "bindings.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::python {

void bindErrors(pybind11::module_& m) {
  pybind11::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  pybind11::register_exception<SolveError>(m, "SolveError", PyExc_RuntimeError);
}

}  // namespace hzdhlip::python
