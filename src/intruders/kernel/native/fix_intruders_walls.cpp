// The cell's walls with the kernel's law (fix_intruders_walls.h says why).
//
// fix ID group intruders/walls hertz/material E e nu tangential mindlin NULL XT MU damping KIND
//     (xplane|yplane|zplane) LO HI ...   (LO or HI NULL: no wall there)
// A wall pair acts as LAMMPS's wall/gran plane does: an atom meets the nearer of the two, a
// flat wall (R* = r_i, m* the atom's mass or its rigid body's), the torque arm r_i, and one
// tangential displacement per atom and wall pair.  Walls are at rest.
#include "fix_intruders_walls.h"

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
constexpr double PI = 3.14159265358979323846;
constexpr double SQRT_THREE_HALVES = 1.22474487139158894067;
constexpr double TWO_SQRT_FIVE_SIXTHS = 1.82574185835055380345;
}    // namespace

FixIntrudersWalls::FixIntrudersWalls(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), naxes(0), dt(0.0), shear(nullptr), fix_rigid(nullptr),
    mass_rigid(nullptr), nmax_rigid(0)
{
  if (narg < 6 || strcmp(arg[3], "hertz/material") != 0)
    error->all(FLERR, "fix intruders/walls: the normal model must be hertz/material E e nu");
  const double e_mod = utils::numeric(FLERR, arg[4], false, lmp);
  const double cor = utils::numeric(FLERR, arg[5], false, lmp);
  const double nu = utils::numeric(FLERR, arg[6], false, lmp);
  double k_t = -2.0;
  law.xt = law.mu = 0.0;
  bool tsuji = true;
  int iarg = 7;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "tangential") == 0) {
      if (iarg + 5 > narg || strcmp(arg[iarg + 1], "mindlin") != 0)
        error->all(FLERR, "fix intruders/walls: tangential must be mindlin KT|NULL XT MU");
      k_t = strcmp(arg[iarg + 2], "NULL") == 0 ? -1.0
                                                : utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      law.xt = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      law.mu = utils::numeric(FLERR, arg[iarg + 4], false, lmp);
      iarg += 5;
    } else if (strcmp(arg[iarg], "damping") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix intruders/walls: damping needs a model");
      if (strcmp(arg[iarg + 1], "tsuji") == 0)
        tsuji = true;
      else if (strcmp(arg[iarg + 1], "coeff_restitution") == 0)
        tsuji = false;
      else
        error->all(FLERR, "fix intruders/walls: damping {} is not compiled in", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "xplane") == 0 || strcmp(arg[iarg], "yplane") == 0 ||
               strcmp(arg[iarg], "zplane") == 0) {
      if (iarg + 3 > narg) error->all(FLERR, "fix intruders/walls: a plane needs LO HI");
      if (naxes == MAX_AXES) error->all(FLERR, "fix intruders/walls: at most three planes");
      axis[naxes] = arg[iarg][0] - 'x';
      lo[naxes] = strcmp(arg[iarg + 1], "NULL") == 0
          ? -NO_WALL
          : utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      hi[naxes] = strcmp(arg[iarg + 2], "NULL") == 0
          ? NO_WALL
          : utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      naxes++;
      iarg += 3;
    } else {
      error->all(FLERR, "fix intruders/walls: keyword {} is not compiled in", arg[iarg]);
    }
  }
  if (k_t == -2.0) error->all(FLERR, "fix intruders/walls: tangential mindlin is required");
  if (naxes == 0) error->all(FLERR, "fix intruders/walls: no plane given");
  if (e_mod <= 0.0 || cor <= 0.0 || cor > 1.0 || law.xt < 0.0 || law.mu < 0.0)
    error->all(FLERR, "fix intruders/walls: illegal coefficients");
  // a wall's stiffness as LAMMPS mixes one material with a rigid flat: E / (2 (1 - nu^2)) and
  // E / (4 (2 - nu) (1 + nu))
  law.kn = FOUR_THIRDS * (e_mod / (2 * (1 - nu * nu)));
  law.kt = k_t == -1.0 ? 8.0 * (e_mod / (4.0 * (2 - nu) * (1 + nu))) : k_t;
  if (tsuji) {
    const double c2 = cor * cor, c3 = c2 * cor, c4 = c2 * c2, c5 = c4 * cor, c6 = c3 * c3;
    double beta = 1.2728 - 4.2783 * cor + 11.087 * c2;
    beta += -22.348 * c3 + 27.467 * c4;
    beta += -18.022 * c5 + 4.8218 * c6;
    law.damp = beta;
  } else {
    const double log_cor = std::log(cor);
    law.damp = -SQRT_THREE_HALVES * TWO_SQRT_FIVE_SIXTHS * log_cor /
        std::sqrt(PI * PI + log_cor * log_cor);
  }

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

  if (neighbor->ago == 0 && fix_rigid) {
    int unused;
    auto body = (int *) fix_rigid->extract("body", unused);
    auto mass_body = (double *) fix_rigid->extract("masstotal", unused);
    if (atom->nmax > nmax_rigid) {
      memory->destroy(mass_rigid);
      nmax_rigid = atom->nmax;
      memory->create(mass_rigid, nmax_rigid, "intruders/walls:mass_rigid");
    }
    for (int i = 0; i < atom->nlocal; i++)
      mass_rigid[i] = body[i] >= 0 ? mass_body[body[i]] : 0.0;
  }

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
      f[i][0] += forces[0];
      f[i][1] += forces[1];
      f[i][2] += forces[2];
      torque[i][0] += radi * tq[0];
      torque[i][1] += radi * tq[1];
      torque[i][2] += radi * tq[2];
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
