// The contact law's arguments and damping coefficient (law_arguments.h says why).
#include "law_arguments.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace IntrudersKernel {

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double SQRT_THREE_HALVES = 1.22474487139158894067;
constexpr double TWO_SQRT_FIVE_SIXTHS = 1.82574185835055380345;

bool is_plane(const char *word)
{
  return strcmp(word, "xplane") == 0 || strcmp(word, "yplane") == 0 ||
      strcmp(word, "zplane") == 0;
}
}    // namespace

LawArguments parse_law(LAMMPS *lmp, int narg, char **arg, int first, const char *who,
                       bool stop_at_planes)
{
  Error *error = lmp->error;
  if (narg < first + 4 || strcmp(arg[first], "hertz/material") != 0)
    error->all(FLERR, "{}: the normal model must be hertz/material E e nu", who);
  LawArguments law;
  law.youngs_Pa = utils::numeric(FLERR, arg[first + 1], false, lmp);
  law.restitution = utils::numeric(FLERR, arg[first + 2], false, lmp);
  law.poisson = utils::numeric(FLERR, arg[first + 3], false, lmp);
  law.kt_given = -2.0;
  law.xt = law.mu = 0.0;
  law.damping = TSUJI;
  int iarg = first + 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "tangential") == 0) {
      if (iarg + 5 > narg || strcmp(arg[iarg + 1], "mindlin") != 0)
        error->all(FLERR, "{}: tangential must be mindlin KT|NULL XT MU", who);
      law.kt_given = strcmp(arg[iarg + 2], "NULL") == 0
          ? -1.0
          : utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      law.xt = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      law.mu = utils::numeric(FLERR, arg[iarg + 4], false, lmp);
      iarg += 5;
    } else if (strcmp(arg[iarg], "damping") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "{}: damping needs a model", who);
      if (strcmp(arg[iarg + 1], "tsuji") == 0)
        law.damping = TSUJI;
      else if (strcmp(arg[iarg + 1], "coeff_restitution") == 0)
        law.damping = COEFF_RESTITUTION;
      else
        error->all(FLERR, "{}: damping {} is not compiled in", who, arg[iarg + 1]);
      iarg += 2;
    } else if (stop_at_planes && is_plane(arg[iarg])) {
      break;
    } else {
      error->all(FLERR, "{}: keyword {} is not compiled in", who, arg[iarg]);
    }
  }
  if (law.kt_given == -2.0) error->all(FLERR, "{}: tangential mindlin is required", who);
  if (law.youngs_Pa <= 0.0 || law.restitution <= 0.0 || law.restitution > 1.0 || law.xt < 0.0 ||
      law.mu < 0.0)
    error->all(FLERR, "{}: illegal coefficients", who);
  law.next = iarg;
  return law;
}

double damping_coefficient(int damping, double cor)
{
  if (damping == TSUJI) {
    // Tsuji's fit of the damping to the restitution (Marshall 2009, eq. 53), as LAMMPS 22 Jul
    // 2025 applies it (no effective-mass factor: its head-on restitution for e = 0.1 is 0.235)
    const double c2 = cor * cor, c3 = c2 * cor, c4 = c2 * c2, c5 = c4 * cor, c6 = c3 * c3;
    double beta = 1.2728 - 4.2783 * cor + 11.087 * c2;
    beta += -22.348 * c3 + 27.467 * c4;
    beta += -18.022 * c5 + 4.8218 * c6;
    return beta;
  }
  // the Hertzian restitution coefficient's damping (exactly e head-on)
  const double log_cor = std::log(cor);
  return -SQRT_THREE_HALVES * TWO_SQRT_FIVE_SIXTHS * log_cor /
      std::sqrt(PI * PI + log_cor * log_cor);
}

}    // namespace IntrudersKernel
