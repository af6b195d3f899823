#include "ttql/core/free_memory.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ttql {

void release_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);  // every arena, not only the main one (glibc >= 2.8)
#endif
}

}  // namespace ttql
