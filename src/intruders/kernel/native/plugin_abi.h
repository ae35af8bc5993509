// The LAMMPS plugin interface, declared here because the wheel ships no lammpsplugin.h.
// Field order and types follow LAMMPS's developer guide (the "Writing plugins" page):
// version, style, name, info, author, a creator (one argument for pair styles, three for
// fixes) and the library handle.  LAMMPS calls lammpsplugin_init(lmp, handle, regfunc) and the
// plugin hands each style to regfunc.
#ifndef INTRUDERS_PLUGIN_ABI_H
#define INTRUDERS_PLUGIN_ABI_H

extern "C" {
typedef void *(intruders_factory1)(void *);
typedef void *(intruders_factory2)(void *, int, char **);

typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    intruders_factory1 *v1;
    intruders_factory2 *v2;
  } creator;
  void *handle;
} intruders_plugin_t;

typedef void (*intruders_regfunc)(intruders_plugin_t *, void *);

void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
// the LAMMPS version (its numeric date, e.g. 20250722) this library was compiled against
int intruders_kernel_built_for();
}

#endif
