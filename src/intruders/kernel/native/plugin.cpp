// Registers pair_style intruders/granular and fix intruders/history with a running LAMMPS.
#include "fix_intruders_history.h"
#include "fix_intruders_walls.h"
#include "lammps.h"
#include "error.h"
#include "pair_intruders_granular.h"
#include "plugin_abi.h"

using namespace LAMMPS_NS;

#ifndef INTRUDERS_LAMMPS_NUMERIC_VERSION
#error "build with -DINTRUDERS_LAMMPS_NUMERIC_VERSION=<the LAMMPS date, e.g. 20250722>"
#endif

static Pair *create_pair(LAMMPS *lmp)
{
  return new PairIntrudersGranular(lmp);
}

static Fix *create_fix(LAMMPS *lmp, int argc, char **argv)
{
  return new FixIntrudersHistory(lmp, argc, argv);
}

static Fix *create_walls(LAMMPS *lmp, int argc, char **argv)
{
  return new FixIntrudersWalls(lmp, argc, argv);
}

extern "C" int intruders_kernel_built_for()
{
  return INTRUDERS_LAMMPS_NUMERIC_VERSION;
}

extern "C" void lammpsplugin_init(void *ptr, void *handle, void *regfunc)
{
  auto lmp = (LAMMPS *) ptr;
  if (lmp->num_ver != INTRUDERS_LAMMPS_NUMERIC_VERSION)
    lmp->error->all(FLERR,
                    "the intruders kernel was built for LAMMPS {} but this is LAMMPS {} ({}): "
                    "reinstall the package (pip install -e .) to rebuild it",
                    INTRUDERS_LAMMPS_NUMERIC_VERSION, lmp->num_ver, lmp->version);
  auto reg = (intruders_regfunc) regfunc;
  intruders_plugin_t plugin;

  plugin.version = lmp->version;
  plugin.style = "pair";
  plugin.name = "intruders/granular";
  plugin.info = "Hertz + Tsuji + Mindlin contact law of the intruders workflow";
  plugin.author = "the intruders project";
  plugin.creator.v1 = (intruders_factory1 *) &create_pair;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "intruders/history";
  plugin.info = "per-atom contact history of pair intruders/granular";
  plugin.creator.v2 = (intruders_factory2 *) &create_fix;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);

  plugin.name = "intruders/walls";
  plugin.info = "the cell's flat walls with the kernel's contact law";
  plugin.creator.v2 = (intruders_factory2 *) &create_walls;
  (*reg)(&plugin, lmp);
}
