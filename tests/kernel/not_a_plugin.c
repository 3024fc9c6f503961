/* A shared library that is no crackle plugin, with a constructor that says when it runs: the
   plugin loader must refuse it without loading it (cli_non_plugin_library_refused_unloaded). */
#include <stdio.h>

__attribute__((constructor)) static void announce(void) { fputs("not_a_plugin: constructor ran\n", stderr); }

int not_a_plugin_answer(void) { return 42; }
