#pragma once
// The contact law between two disks: linear spring-dashpot along the normal, Cundall-Strack
// tangential spring capped by Coulomb friction (Cundall & Strack 1979; the linear model of
// da Cruz et al. 2005 and of LAMMPS's hooke/history).
#include <cmath>
#include <numbers>

namespace kin::sim {

// What the Coulomb limit mu F_n takes as F_n. The damped normal force pulls (F_n < 0) at the
// end of a contact, when the disks part faster than the spring pushes: `compressive` allows no
// friction then (mu max(F_n, 0)), `magnitude` allows mu |F_n| (LAMMPS's pair granular). The
// difference shows in collisional flows, a little: at I = 0.1 (3000 grains, 30 strains) the
// magnitude cap gives mu 0.3816 +- 0.0010 and phi 0.7818 +- 0.0003 against 0.3784 +- 0.0010
// and 0.7824 +- 0.0003 (2.3 and 1.5 errors apart; examples/paper/measured/README.md).
enum class FrictionCap { compressive, magnitude };

struct ContactLaw {
  double normal_stiffness = 1000.0;  // k_n (force per length; 1000 P in the paper)
  double tangential_ratio = 0.5;     // k_t / k_n
  double friction = 0.5;             // Coulomb coefficient
  double restitution = 0.5;          // normal coefficient of restitution
  FrictionCap friction_cap = FrictionCap::compressive;

  double tangential_stiffness() const { return tangential_ratio * normal_stiffness; }
  // Damping ratio zeta of the normal oscillator that gives `restitution` exactly: a head-on
  // collision lasts half a damped period and leaves with e = exp(-pi zeta / sqrt(1 - zeta^2)).
  double damping_ratio() const {
    const double l = std::log(restitution);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  }
  // Normal damping coefficient gamma_n (force per velocity) for a pair of reduced mass m.
  double normal_damping(double reduced_mass) const {
    return 2.0 * damping_ratio() * std::sqrt(reduced_mass * normal_stiffness);
  }
  // Duration of a head-on contact for a pair of reduced mass m: half the damped period.
  double contact_time(double reduced_mass) const {
    const double zeta = damping_ratio();
    return std::numbers::pi / (std::sqrt(normal_stiffness / reduced_mass) * std::sqrt(1.0 - zeta * zeta));
  }
};

}  // namespace kin::sim
