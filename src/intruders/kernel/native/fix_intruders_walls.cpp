// The cell's walls with the kernel's law (fix_intruders_walls.h says why).
//
// fix ID group intruders/walls hertz/material E e nu tangential mindlin NULL XT MU damping KIND
//     (xplane|yplane|zplane) LO HI ...   (LO or HI NULL: no wall there)
// A wall pair acts as LAMMPS's wall/gran plane does: an atom meets the nearer of the two, a
// flat wall (R* = r_i, m* the atom's mass or its rigid body's), the torque arm r_i, and one
// tangential displacement per atom and wall pair.  Walls are at rest.
#include "fix_intruders_walls.h"

#include "body_masses.h"
#include "law_arguments.h"

#include "atom.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace IntrudersKernel;

namespace {
constexpr double NO_WALL = 1.0e300;
constexpr double FOUR_THIRDS = 4.0 / 3.0;
}    // namespace

FixIntrudersWalls::FixIntrudersWalls(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), naxes(0), dt(0.0), shear(nullptr), fix_rigid(nullptr),
    mass_rigid(nullptr), nmax_rigid(0)
{
  const LawArguments given = parse_law(lmp, narg, arg, 3, "fix intruders/walls", true);
  const double e_mod = given.youngs_Pa, nu = given.poisson;
  int iarg = given.next;
  while (iarg < narg) {
    if (iarg + 3 > narg) error->all(FLERR, "fix intruders/walls: a plane needs LO HI");
    if (naxes == MAX_AXES) error->all(FLERR, "fix intruders/walls: at most three planes");
    if (strcmp(arg[iarg], "xplane") != 0 && strcmp(arg[iarg], "yplane") != 0 &&
        strcmp(arg[iarg], "zplane") != 0)
      error->all(FLERR, "fix intruders/walls: keyword {} is not compiled in", arg[iarg]);
    axis[naxes] = arg[iarg][0] - 'x';
    lo[naxes] = strcmp(arg[iarg + 1], "NULL") == 0
        ? -NO_WALL
        : utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    hi[naxes] = strcmp(arg[iarg + 2], "NULL") == 0
        ? NO_WALL
        : utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    naxes++;
    iarg += 3;
  }
  if (naxes == 0) error->all(FLERR, "fix intruders/walls: no plane given");
  // a wall's stiffness as LAMMPS mixes one material with a rigid flat: E / (2 (1 - nu^2)) and
  // E / (4 (2 - nu) (1 + nu))
  law.kn = FOUR_THIRDS * (e_mod / (2 * (1 - nu * nu)));
  law.kt = given.kt_given == -1.0 ? 8.0 * (e_mod / (4.0 * (2 - nu) * (1 + nu)))
                                  : given.kt_given;
  law.damp = damping_coefficient(given.damping, given.restitution);
  law.xt = given.xt;
  law.mu = given.mu;

  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = 3 * naxes;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixIntrudersWalls::~FixIntrudersWalls()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(shear);
  memory->destroy(mass_rigid);
}

int FixIntrudersWalls::setmask()
{
  return POST_FORCE;
}

void FixIntrudersWalls::init()
{
  dt = update->dt;
  fix_rigid = nullptr;
  for (auto &ifix : modify->get_fix_list())
    if (ifix->rigid_flag) {
      fix_rigid = ifix;
      break;
    }
}

void FixIntrudersWalls::setup(int vflag)
{
  post_force(vflag);
}

void FixIntrudersWalls::reset_dt()
{
  dt = update->dt;
}

void FixIntrudersWalls::post_force(int)
{
  const bool history_update = update->setupflag == 0;

  if (neighbor->ago == 0 && fix_rigid)
    refresh_body_masses(atom, memory, fix_rigid, mass_rigid, nmax_rigid);

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double at_rest[3] = {0.0, 0.0, 0.0};

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double radi = radius[i];
    for (int w = 0; w < naxes; w++) {
      const int a = axis[w];
      double *xi_shear = &shear[i][3 * w];
      // signed distance to the nearer wall of the pair
      const double del1 = x[i][a] - lo[w];
      const double del2 = hi[w] - x[i][a];
      double dx[3] = {0.0, 0.0, 0.0};
      dx[a] = del1 < del2 ? del1 : -del2;
      const double rsq = dot3(dx, dx);
      if (!(rsq < radi * radi)) {
        xi_shear[0] = xi_shear[1] = xi_shear[2] = 0.0;
        continue;
      }
      double meff = rmass[i];
      if (fix_rigid && mass_rigid[i] > 0.0) meff = mass_rigid[i];
      double forces[3], tq[3];
      const double r = std::sqrt(rsq);
      contact_force(law, dx, r, 1.0 / r, radi, 0.0, radi, radi, v[i], at_rest, omega[i], at_rest,
                    meff, xi_shear, history_update, dt, forces, tq);
      add_contact(f[i], torque[i], forces, 1.0, tq, radi);
    }
  }
}

void FixIntrudersWalls::grow_arrays(int nmax)
{
  memory->grow(shear, nmax, 3 * MAX_AXES, "intruders/walls:shear");
}

void FixIntrudersWalls::copy_arrays(int i, int j, int)
{
  for (int m = 0; m < 3 * naxes; m++) shear[j][m] = shear[i][m];
}

void FixIntrudersWalls::set_arrays(int i)
{
  for (int m = 0; m < 3 * MAX_AXES; m++) shear[i][m] = 0.0;
}

int FixIntrudersWalls::pack_exchange(int i, double *buf)
{
  for (int m = 0; m < 3 * naxes; m++) buf[m] = shear[i][m];
  return 3 * naxes;
}

int FixIntrudersWalls::unpack_exchange(int nlocal, double *buf)
{
  for (int m = 0; m < 3 * naxes; m++) shear[nlocal][m] = buf[m];
  return 3 * naxes;
}

int FixIntrudersWalls::pack_restart(int i, double *buf)
{
  buf[0] = 3 * naxes + 1;
  for (int m = 0; m < 3 * naxes; m++) buf[m + 1] = shear[i][m];
  return 3 * naxes + 1;
}

void FixIntrudersWalls::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < 3 * naxes; k++) shear[nlocal][k] = extra[nlocal][m++];
}

int FixIntrudersWalls::size_restart(int)
{
  return 3 * naxes + 1;
}

int FixIntrudersWalls::maxsize_restart()
{
  return 3 * naxes + 1;
}
