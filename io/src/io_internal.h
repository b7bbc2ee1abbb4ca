/* Internals of trishake_io (prefix tsio__). Not installed. */
#ifndef TRISHAKE_IO_INTERNAL_H
#define TRISHAKE_IO_INTERNAL_H

#include "trishake/io.h"


/* The robot file's scalar fields, in tsk_robot order: one list that drives
 * the reader, the writer and the reader's list of known keys, so the three
 * cannot disagree. gravity_mps2 (a 2-array) and limits (an object) are
 * handled by name next to these lists. */
#define TSIO__ROBOT_NUMBERS(X)                                                                     \
  X(base_side_m)                                                                                   \
  X(platform_side_m)                                                                               \
  X(link_length_m)                                                                                 \
  X(link_com_m)                                                                                    \
  X(slider_mass_kg)                                                                                \
  X(link_mass_kg)                                                                                  \
  X(link_inertia_kgm2)                                                                             \
  X(platform_mass_kg)                                                                              \
  X(platform_inertia_kgm2)
#define TSIO__ROBOT_NUMBERS_AFTER_GRAVITY(X) X(slider_damping_Nspm)
#define TSIO__LIMITS_NUMBERS(X)                                                                    \
  X(stroke_half_m)                                                                                 \
  X(force_peak_N)                                                                                  \
  X(speed_max_mps)                                                                                 \
  X(cos_phi_a_min)                                                                                 \
  X(cond_h_max)

#endif
