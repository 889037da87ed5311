#pragma once
// Adaptive time step (thesis eq. 2.36 plus the force criterion of Monaghan 1992):
//   dt = min( V rho h^2/eta,  C h/(c + |u|max),  F sqrt(h/|a|max) )
#include <algorithm>
#include <cmath>
#include <limits>

namespace uwx {

struct DtFactors {
  double viscous = 0.125;  ///< V (thesis 0.125)
  double cfl = 0.25;       ///< C (thesis 1.0; 0.25 is the usual WCSPH choice)
  double force = 0.25;     ///< F
};

struct DtLimits {
  double viscous = std::numeric_limits<double>::infinity();
  double acoustic = std::numeric_limits<double>::infinity();
  double force = std::numeric_limits<double>::infinity();
  double capillary = std::numeric_limits<double>::infinity();  ///< surface tension (below)
  double mach = 0.0;  ///< |u|max / c_max of the state the limits were taken from
  double dt() const { return std::min({viscous, acoustic, force, capillary}); }
};

/// nu_max = max eta/rho over the particles (0 for inviscid).
inline DtLimits stable_dt(double h, double c_max, double u_max, double a_max, double nu_max,
                          const DtFactors& f) {
  DtLimits l;
  if (nu_max > 0) l.viscous = f.viscous * h * h / nu_max;
  if (c_max + u_max > 0) l.acoustic = f.cfl * h / (c_max + u_max);
  if (a_max > 0) l.force = f.force * std::sqrt(h / a_max);
  if (c_max > 0) l.mach = u_max / c_max;
  return l;
}

/// Capillary limit (Brackbill et al. 1992; Adami et al. 2010 eq. 19):
///   dt <= 0.25 sqrt(rho_min h^3 / (2 pi sigma)).
inline double capillary_dt(double h, double rho_min, double sigma) {
  return sigma > 0 ? 0.25 * std::sqrt(rho_min * h * h * h / (2.0 * M_PI * sigma))
                   : std::numeric_limits<double>::infinity();
}

}  // namespace uwx
