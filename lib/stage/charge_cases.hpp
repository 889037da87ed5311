#pragma once
// The two cases of an explosion run (docs/architecture.md "Explosion pipeline"): a bubble-stage
// case with a `charge:` section first runs the charge's shock stage, a 1D spherical case built here
// (the free-field shock of a sphere is spherically symmetric and is resolved there at a fraction of
// a millimetre, docs/validation.md), until the transition fires; the bubble stage then starts from
// the sized bubble: a gas sphere of radius Rmax at the charge centre, the gas at P(Rmax) (thesis
// eq. 2.43), at rest.
#include <memory>
#include <string>

#include "bubble/radial_profile.hpp"
#include "bubble/transition.hpp"
#include "io/case_config.hpp"
#include "io/explosion_config.hpp"  // charge_radius

namespace uwx {

/// The charge's shock-stage case: TNT (JWL) to the charge radius in the case's water
/// (Mie-Grueneisen, its density) out to charge.shock.radius charge radii, 1D spherical,
/// programmed burn from the centre, the numerics of charge.shock and the transition criterion of
/// charge:; named <case>_shock. Its resolved_yaml is the explosion case's, which makes it.
CaseConfig shock_case(const CaseConfig& bubble_case);

/// `bubble_case` with the bubble of `sizing`: a sphere (2D: circle) of the charge's gas
/// material, radius sizing.r_max_used, at charge.centre, the gas law's pressure P(Rmax) at the
/// gas density, the liquid around it in the field of a bubble at rest. With
/// charge.bubble_start: transition, a sphere of radius R0 instead, the gas law
/// p = P0 (rho / rho0)^kappa with rho0 = W / V0, and the gas and the liquid around it in the
/// state of `profile` (the shock stage's at t*). Throws ConfigError when the bubble (at its
/// maximum) does not fit in the domain.
CaseConfig bubble_case_with(const CaseConfig& bubble_case, const bubble::BubbleSizing& sizing,
                            std::shared_ptr<const bubble::RadialProfile> profile = nullptr);

}  // namespace uwx
