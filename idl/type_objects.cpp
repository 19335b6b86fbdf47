// The only file that includes the -typeobject header (its global `using namespace` breaks Eigen).
#include "contimo_idl/type_objects.hpp"

#include <mutex>

#include "contimoTypeObject.h"

namespace contimo::idl {

void register_type_objects() {
  static std::once_flag once;
  std::call_once(once, [] { registercontimoTypes(); });
}

}  // namespace contimo::idl
