// pair_style intruders/granular (pair_intruders_granular.h says what and why).
//
// The law, per contact of spheres i and j (SI): overlap delta = r_i + r_j - |x_i - x_j|,
// R* = r_i r_j / (r_i + r_j), contact radius a = sqrt(delta R*).
//   normal:     F_n = k_n a delta with k_n = 4/3 E*,  E* = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)
//   damping:    F_d = -eta v_n, eta = beta sqrt(m* F_n / delta); beta from the restitution e:
//               Tsuji's polynomial ("tsuji"), or -sqrt(3/2) 2 sqrt(5/6) ln e /
//               sqrt(pi^2 + ln^2 e) ("coeff_restitution")
//   tangential: Mindlin, F_t = -k_t a xi - x_t eta v_t, k_t = 8 G* (G* from E and nu when NULL),
//               xi the tangential displacement kept per contact, rotated into the tangent plane
//               each step; |F_t| capped at mu |F_n + F_d| with xi reset to the capped spring
//   torque:     -(n x F_t) times each sphere's distance to the contact point (r - delta/2)
// m* uses a rigid body's whole mass for its atoms.  These are the equations LAMMPS documents for
// pair granular's hertz/material, tsuji (or coeff_restitution) and mindlin sub-models; the
// project's tests hold every force and torque equal to pair granular's to round-off.
#include "pair_intruders_granular.h"

#include "contact_law.h"
#include "body_masses.h"
#include "law_arguments.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_intruders_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace IntrudersKernel;

namespace {
constexpr double FOUR_THIRDS = 4.0 / 3.0;
double effective_youngs(double e1, double e2, double nu1, double nu2)
{
  return 1 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
}
double effective_shear(double e1, double e2, double nu1, double nu2)
{
  return 1 / (2 * (2 - nu1) * (1 + nu1) / e1 + 2 * (2 - nu2) * (1 + nu2) / e2);
}
}    // namespace

PairIntrudersGranular::PairIntrudersGranular(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 0;
  restartinfo = 0;    // every stage declares the style and its coefficients itself
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  comm_forward = 1;
  youngs = restitution = poisson = kt_given = xt = mu = nullptr;
  kn = kt = damp = nullptr;
  damping_kind = nullptr;
  onerad_dynamic = onerad_frozen = maxrad_dynamic = maxrad_frozen = nullptr;
  fix_rigid = nullptr;
  mass_rigid = nullptr;
  nmax = 0;
  freeze_group_bit = 0;
  history = nullptr;
  list_holds_history = false;
  loaded_at_build = -1;
}

PairIntrudersGranular::~PairIntrudersGranular()
{
  if (copymode) return;
  if (history) history->pair = nullptr;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(youngs);
    memory->destroy(restitution);
    memory->destroy(poisson);
    memory->destroy(kt_given);
    memory->destroy(xt);
    memory->destroy(mu);
    memory->destroy(damping_kind);
    memory->destroy(kn);
    memory->destroy(kt);
    memory->destroy(damp);
    delete[] onerad_dynamic;
    delete[] onerad_frozen;
    delete[] maxrad_dynamic;
    delete[] maxrad_frozen;
  }
  memory->destroy(mass_rigid);
}

void PairIntrudersGranular::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(youngs, n, n, "pair:youngs");
  memory->create(restitution, n, n, "pair:restitution");
  memory->create(poisson, n, n, "pair:poisson");
  memory->create(kt_given, n, n, "pair:kt_given");
  memory->create(xt, n, n, "pair:xt");
  memory->create(mu, n, n, "pair:mu");
  memory->create(damping_kind, n, n, "pair:damping_kind");
  memory->create(kn, n, n, "pair:kn");
  memory->create(kt, n, n, "pair:kt");
  memory->create(damp, n, n, "pair:damp");
  onerad_dynamic = new double[n];
  onerad_frozen = new double[n];
  maxrad_dynamic = new double[n];
  maxrad_frozen = new double[n];
}

void PairIntrudersGranular::settings(int narg, char **)
{
  if (narg != 0) error->all(FLERR, "pair_style intruders/granular takes no arguments");
}

// pair_coeff I J hertz/material E e nu tangential mindlin KT|NULL XT MU damping tsuji|coeff_restitution
// (the subset of pair granular's syntax this law is; anything else is refused by name)
void PairIntrudersGranular::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const LawArguments law = parse_law(lmp, narg, arg, 2, "pair intruders/granular", false);
  const double e_mod = law.youngs_Pa, e_rest = law.restitution, nu = law.poisson;
  const double k_t = law.kt_given;

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      youngs[i][j] = e_mod;
      restitution[i][j] = e_rest;
      poisson[i][j] = nu;
      kt_given[i][j] = k_t;
      xt[i][j] = law.xt;
      mu[i][j] = law.mu;
      damping_kind[i][j] = law.damping;
      // as given for this pair: one material on both sides
      kn[i][j] = FOUR_THIRDS * effective_youngs(e_mod, e_mod, nu, nu);
      kt[i][j] = k_t == -1.0 ? 8.0 * effective_shear(e_mod, e_mod, nu, nu) : k_t;
      damp[i][j] = damping_coefficient(law.damping, e_rest);
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

void PairIntrudersGranular::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair intruders/granular requires atom style sphere");
  if (!comm->ghost_velocity)
    error->all(FLERR, "pair intruders/granular requires ghost atoms store velocity");
  if (force->newton_pair)
    error->all(FLERR, "pair intruders/granular keeps contact history for newton off only");

  neighbor->add_request(this, NeighConst::REQ_SIZE);

  // the companion fix that carries the history when atoms move
  Fix *found = modify->get_fix_by_id(HISTORY_FIX_ID);
  if (!found)
    found = modify->add_fix(std::string(HISTORY_FIX_ID) + " all intruders/history");
  history = dynamic_cast<FixIntrudersHistory *>(found);
  if (!history) error->all(FLERR, "fix {} is not an intruders/history fix", HISTORY_FIX_ID);
  history->pair = this;
  list_holds_history = false;
  loaded_at_build = -1;

  fix_rigid = nullptr;
  for (auto &ifix : modify->get_fix_list())
    if (ifix->rigid_flag) {
      fix_rigid = ifix;
      break;
    }
  freeze_group_bit = 0;
  auto freezes = modify->get_fix_by_style("^freeze");
  if (!freezes.empty()) freeze_group_bit = freezes.front()->groupbit;

  // largest radius of each type: atoms present, and what a pour or deposit will insert
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++) {
    onerad_dynamic[i] = onerad_frozen[i] = 0.0;
    for (auto &ipour : modify->get_fix_by_style("^pour")) {
      int itype = i;
      auto maxrad = (double *) ipour->extract("radius", itype);
      if (maxrad && *maxrad > 0.0) onerad_dynamic[i] = *maxrad;
    }
    for (auto &idep : modify->get_fix_by_style("^deposit")) {
      int itype = i;
      auto maxrad = (double *) idep->extract("radius", itype);
      if (maxrad && *maxrad > 0.0) onerad_dynamic[i] = MAX(onerad_dynamic[i], *maxrad);
    }
  }
  double *radius = atom->radius;
  int *mask = atom->mask;
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (mask[i] & freeze_group_bit)
      onerad_frozen[type[i]] = MAX(onerad_frozen[type[i]], radius[i]);
    else
      onerad_dynamic[type[i]] = MAX(onerad_dynamic[type[i]], radius[i]);
  }
  MPI_Allreduce(&onerad_dynamic[1], &maxrad_dynamic[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&onerad_frozen[1], &maxrad_frozen[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
}

double PairIntrudersGranular::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    if (setflag[i][i] == 0 || setflag[j][j] == 0)
      error->all(FLERR, "pair intruders/granular: coefficients of {} {} are not set", i, j);
    if (damping_kind[i][i] != damping_kind[j][j])
      error->all(FLERR, "pair intruders/granular: types {} and {} use different damping", i, j);
    // LAMMPS's mixing of the granular models: E* of the two materials, the rest geometric;
    // a NULL tangential stiffness then follows from the mixed E* and Poisson ratio
    const double e_star = effective_youngs(youngs[i][i], youngs[j][j], poisson[i][i],
                                           poisson[j][j]);
    youngs[i][j] = e_star;
    restitution[i][j] = std::sqrt(restitution[i][i] * restitution[j][j]);
    poisson[i][j] = std::sqrt(poisson[i][i] * poisson[j][j]);
    const bool null_kt = kt_given[i][i] == -1.0 || kt_given[j][j] == -1.0;
    kt_given[i][j] = null_kt ? -1.0 : std::sqrt(kt_given[i][i] * kt_given[j][j]);
    xt[i][j] = std::sqrt(xt[i][i] * xt[j][j]);
    mu[i][j] = std::sqrt(mu[i][i] * mu[j][j]);
    damping_kind[i][j] = damping_kind[i][i];
    kn[i][j] = FOUR_THIRDS * e_star;
    kt[i][j] = null_kt ? 8.0 * effective_shear(e_star, e_star, poisson[i][j], poisson[i][j])
                       : kt_given[i][j];
    damp[i][j] = damping_coefficient(damping_kind[i][j], restitution[i][j]);
  }
  youngs[j][i] = youngs[i][j];
  restitution[j][i] = restitution[i][j];
  poisson[j][i] = poisson[i][j];
  kt_given[j][i] = kt_given[i][j];
  xt[j][i] = xt[i][j];
  mu[j][i] = mu[i][j];
  damping_kind[j][i] = damping_kind[i][j];
  kn[j][i] = kn[i][j];
  kt[j][i] = kt[i][j];
  damp[j][i] = damp[i][j];

  double cutoff;
  if ((maxrad_dynamic[i] > 0.0 && maxrad_dynamic[j] > 0.0) ||
      (maxrad_dynamic[i] > 0.0 && maxrad_frozen[j] > 0.0) ||
      (maxrad_frozen[i] > 0.0 && maxrad_dynamic[j] > 0.0)) {
    cutoff = maxrad_dynamic[i] + maxrad_dynamic[j];
    cutoff = MAX(cutoff, maxrad_frozen[i] + maxrad_dynamic[j]);
    cutoff = MAX(cutoff, maxrad_dynamic[i] + maxrad_frozen[j]);
  } else {
    double largest = 0.0;
    for (int k = 1; k <= atom->ntypes; k++) {
      largest = MAX(largest, 2.0 * maxrad_dynamic[k]);
      largest = MAX(largest, 2.0 * maxrad_frozen[k]);
    }
    cutoff = largest;
  }
  return cutoff;
}

// list-aligned arrays -> per-atom store (before atoms move, after a run)
void PairIntrudersGranular::store_history()
{
  if (!history || !list_holds_history) return;
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  history->clear_local(nlocal);
  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int p = first[ii] + jj;
      if (!touching[p]) continue;
      const int j = jlist[jj] & NEIGHMASK;
      history->add(i, tag[j], &shear[3 * p], 1.0);
      if (j < nlocal) history->add(j, tag[i], &shear[3 * p], -1.0);
    }
  }
  list_holds_history = false;
}

// per-atom store -> arrays aligned with a freshly built list
void PairIntrudersGranular::load_history()
{
  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  tagint *tag = atom->tag;
  first.resize(inum + 1);
  int total = 0;
  for (int ii = 0; ii < inum; ii++) {
    first[ii] = total;
    total += numneigh[ilist[ii]];
  }
  first[inum] = total;
  touching.assign(total, 0);
  shear.assign(3 * (size_t) total, 0.0);
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (history->npartner[i] == 0) continue;
    int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double *found = history->find(i, tag[j]);
      if (!found) continue;
      const int p = first[ii] + jj;
      touching[p] = 1;
      for (int k = 0; k < 3; k++) shear[3 * p + k] = found[k];
    }
  }
  list_holds_history = true;
  loaded_at_build = neighbor->ncalls;
}

void PairIntrudersGranular::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // the history advances on steps, not at a run's setup
  const bool history_update = update->setupflag == 0;
  const double dt = update->dt;

  if (!list_holds_history || loaded_at_build != neighbor->ncalls) load_history();

  // a rigid body's whole mass for each of its atoms, refreshed with each new list
  if (fix_rigid && neighbor->ago == 0) {
    refresh_body_masses(atom, memory, fix_rigid, mass_rigid, nmax);
    comm->forward_comm(this);
  }

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double *special_lj = force->special_lj;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double radi = radius[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      if (factor_lj == 0) continue;
      const int p = first[ii] + jj;
      double *xi_shear = &shear[3 * p];

      const double dx[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dot3(dx, dx);
      const double radj = radius[j];
      const double radsum = radi + radj;
      if (rsq >= radsum * radsum) {
        touching[p] = 0;
        xi_shear[0] = xi_shear[1] = xi_shear[2] = 0.0;
        continue;
      }
      touching[p] = 1;
      const int jtype = type[j];

      double mi = rmass[i], mj = rmass[j];
      if (fix_rigid) {
        if (mass_rigid[i] > 0.0) mi = mass_rigid[i];
        if (mass_rigid[j] > 0.0) mj = mass_rigid[j];
      }
      // one division for 1/r, R* = r_i r_j / (r_i + r_j) and m* = m_i m_j / (m_i + m_j)
      const double r = std::sqrt(rsq);
      const double msum = mi + mj;
      const double inverse = 1.0 / (r * radsum * msum);
      const double rinv = radsum * msum * inverse;
      const double reff = radi * radj * (r * msum * inverse);
      double meff = mi * mj * (r * radsum * inverse);
      if (mask[i] & freeze_group_bit) meff = mj;
      if (mask[j] & freeze_group_bit) meff = mi;

      const Law law = {kn[itype][jtype], kt[itype][jtype], damp[itype][jtype], xt[itype][jtype],
                       mu[itype][jtype]};
      double forces[3], tq[3];
      const double delta =
          contact_force(law, dx, r, rinv, radi, radj, radsum, reff, v[i], v[j], omega[i],
                        omega[j], meff, xi_shear, history_update, dt, forces, tq);
      // -(n x F_t), at each sphere's distance to the contact point
      const double arm_i = (radi - 0.5 * delta) * factor_lj;
      const double arm_j = (radj - 0.5 * delta) * factor_lj;
      for (int k = 0; k < 3; k++) forces[k] *= factor_lj;

      add_contact(f[i], torque[i], forces, 1.0, tq, arm_i);
      if (newton_pair || j < nlocal) add_contact(f[j], torque[j], forces, -1.0, tq, arm_j);
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, forces[0], forces[1], forces[2], dx[0],
                     dx[1], dx[2]);
    }
  }
}

int PairIntrudersGranular::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  for (int i = 0; i < n; i++) buf[i] = mass_rigid[list_[i]];
  return n;
}

void PairIntrudersGranular::unpack_forward_comm(int n, int first_, double *buf)
{
  for (int i = 0; i < n; i++) mass_rigid[first_ + i] = buf[i];
}
