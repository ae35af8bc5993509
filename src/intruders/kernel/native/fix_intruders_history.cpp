// Per-atom contact history for pair intruders/granular (fix_intruders_history.h says why).
#include "fix_intruders_history.h"

#include "atom.h"
#include "error.h"
#include "memory.h"
#include "pair_intruders_granular.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIntrudersHistory::FixIntrudersHistory(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), npartner(nullptr), partner(nullptr), values(nullptr),
    grown(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix intruders/history command: no arguments");
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = 1 + MAX_PARTNERS * (1 + VALUES);
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixIntrudersHistory::~FixIntrudersHistory()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(npartner);
  memory->destroy(partner);
  memory->destroy(values);
}

int FixIntrudersHistory::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_RUN;
}

// a run's setup rebuilds the lists too: the same as before any rebuild
void FixIntrudersHistory::setup_pre_exchange()
{
  pre_exchange();
}

// atoms are about to move between slots or ranks: take the history back from the pair's list
void FixIntrudersHistory::pre_exchange()
{
  if (pair) pair->store_history();
}

void FixIntrudersHistory::min_pre_exchange()
{
  pre_exchange();
}

// between runs atoms may be deleted, created or written to a restart file
void FixIntrudersHistory::post_run()
{
  pre_exchange();
}

void FixIntrudersHistory::clear_local(int nlocal)
{
  for (int i = 0; i < nlocal; i++) npartner[i] = 0;
}

void FixIntrudersHistory::add(int i, tagint tag, const double *v, double sign)
{
  const int n = npartner[i];
  if (n >= MAX_PARTNERS)
    error->one(FLERR, "fix intruders/history: atom {} has more than {} contacts", atom->tag[i],
               MAX_PARTNERS);
  partner[i][n] = tag;
  for (int k = 0; k < VALUES; k++) values[i][VALUES * n + k] = sign * v[k];
  npartner[i] = n + 1;
}

const double *FixIntrudersHistory::find(int i, tagint tag) const
{
  const int n = npartner[i];
  for (int m = 0; m < n; m++)
    if (partner[i][m] == tag) return &values[i][VALUES * m];
  return nullptr;
}

void FixIntrudersHistory::grow_arrays(int nmax)
{
  memory->grow(npartner, nmax, "intruders/history:npartner");
  memory->grow(partner, nmax, MAX_PARTNERS, "intruders/history:partner");
  memory->grow(values, nmax, MAX_PARTNERS * VALUES, "intruders/history:values");
  // a new slot holds no contacts until an atom arrives in it with its own
  for (int i = grown; i < nmax; i++) npartner[i] = 0;
  if (nmax > grown) grown = nmax;
}

void FixIntrudersHistory::copy_arrays(int i, int j, int /*delflag*/)
{
  const int n = npartner[i];
  npartner[j] = n;
  std::memcpy(partner[j], partner[i], sizeof(tagint) * n);
  std::memcpy(values[j], values[i], sizeof(double) * VALUES * n);
}

void FixIntrudersHistory::set_arrays(int i)
{
  npartner[i] = 0;
}

int FixIntrudersHistory::pack_exchange(int i, double *buf)
{
  int m = 0;
  buf[m++] = npartner[i];
  for (int n = 0; n < npartner[i]; n++) {
    buf[m++] = ubuf(partner[i][n]).d;
    for (int k = 0; k < VALUES; k++) buf[m++] = values[i][VALUES * n + k];
  }
  return m;
}

int FixIntrudersHistory::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  npartner[nlocal] = static_cast<int>(buf[m++]);
  for (int n = 0; n < npartner[nlocal]; n++) {
    partner[nlocal][n] = (tagint) ubuf(buf[m++]).i;
    for (int k = 0; k < VALUES; k++) values[nlocal][VALUES * n + k] = buf[m++];
  }
  return m;
}

// restart layout per atom: the count of values (this one included), npartner, then per partner
// its tag and its values
int FixIntrudersHistory::pack_restart(int i, double *buf)
{
  int m = 1;
  buf[m++] = npartner[i];
  for (int n = 0; n < npartner[i]; n++) {
    buf[m++] = ubuf(partner[i][n]).d;
    for (int k = 0; k < VALUES; k++) buf[m++] = values[i][VALUES * n + k];
  }
  buf[0] = m;
  return m;
}

void FixIntrudersHistory::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  npartner[nlocal] = static_cast<int>(extra[nlocal][m++]);
  for (int n = 0; n < npartner[nlocal]; n++) {
    partner[nlocal][n] = (tagint) ubuf(extra[nlocal][m++]).i;
    for (int k = 0; k < VALUES; k++) values[nlocal][VALUES * n + k] = extra[nlocal][m++];
  }
}

int FixIntrudersHistory::size_restart(int i)
{
  return 2 + npartner[i] * (1 + VALUES);
}

int FixIntrudersHistory::maxsize_restart()
{
  return 2 + MAX_PARTNERS * (1 + VALUES);
}
