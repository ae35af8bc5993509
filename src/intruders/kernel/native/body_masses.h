// Each local atom's rigid-body mass (0 for an atom in no body): m* of a contact with a clump
// atom is taken with the whole body's mass, as pair granular and fix wall/gran take it.
#ifndef INTRUDERS_BODY_MASSES_H
#define INTRUDERS_BODY_MASSES_H

#include "atom.h"
#include "fix.h"
#include "memory.h"

namespace IntrudersKernel {

// refresh ``mass`` (grown to atom->nmax, ``capacity`` its size) from the rigid-body fix
inline void refresh_body_masses(LAMMPS_NS::Atom *atom, LAMMPS_NS::Memory *memory,
                                LAMMPS_NS::Fix *fix_rigid, double *&mass, int &capacity)
{
  int unused;
  auto body = (int *) fix_rigid->extract("body", unused);
  auto mass_body = (double *) fix_rigid->extract("masstotal", unused);
  if (atom->nmax > capacity) {
    memory->destroy(mass);
    capacity = atom->nmax;
    memory->create(mass, capacity, "intruders:body_mass");
  }
  for (int i = 0; i < atom->nlocal; i++) mass[i] = body[i] >= 0 ? mass_body[body[i]] : 0.0;
}

}    // namespace IntrudersKernel

#endif
