/* dl_symbol.h: looking up a C ABI function in a library loaded with dlopen,
 * for the example engine hosts. */
#ifndef C2G2_EXAMPLES_DL_SYMBOL_H
#define C2G2_EXAMPLES_DL_SYMBOL_H

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

/* Stores the function `name` of `library` in the function pointer at `slot`
 * (POSIX's way of turning dlsym's object pointer into a function pointer);
 * 0 and a message naming `host` when the library lacks it. */
static int resolve(void* library, const char* host, const char* name, void* slot) {
  void* symbol = dlsym(library, name);
  if (!symbol) {
    fprintf(stderr, "%s: %s not found in the library\n", host, name);
    return 0;
  }
  memcpy(slot, &symbol, sizeof symbol);
  return 1;
}

#endif
