#include "io/case_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "eos/cavitation.hpp"
#include "io/case_config.hpp"

namespace uwx {

namespace {

// The struct members' initialisers are the defaults of the keys that set them.
const CaseConfig kCase{};
const TransitionConfig kTransition{};
const ChargeConfig kCharge{};
const RefinementConfig kRefine{};
const JwlEos kJwl{};
const MieGruneisenEos kMg{};
const PolynomialWaterEos kPoly{};
const PolytropicGasEos kGas{};

const std::vector<KeySpec> kSchema{
    {.key = "case",
     .section = "top",
     .type = KeyType::name,
     .required = true,
     .help = "Name of the case: the default output folder is `out/<case>` and the field files are "
             "`<case>.xmf`, `<case>_NNNNNN.h5`: letters, digits, `_ - .` only, not starting with "
             "a dot, at most 100 characters."},
    {.key = "dimension",
     .section = "top",
     .type = KeyType::integer,
     .required = true,
     .lo = 1.0,
     .hi = 3.0,
     .allowed = "1, 2 or 3",
     .help = "Number of space dimensions. Fixes the length of every \"D numbers\" list and which "
             "wall faces exist."},
    {.key = "stage",
     .section = "top",
     .type = KeyType::choice,
     .choices = "bubble|shock",
     .dflt_choice = "bubble",
     .help = "Which solver runs the case. `bubble`: the weakly compressible bubble-stage solver "
             "(Tait water, dam break). `shock`: the shock-stage solver (JWL detonation products, "
             "Mie–Grüneisen water, energy equation, variable h; docs/theory.md \"Shock-stage "
             "equations\"). Written to `config.resolved.yaml` only when given."},
    {.key = "domain",
     .section = "top",
     .type = KeyType::map,
     .required = true,
     .help = "The box the particles live in; see below."},
    {.key = "particles",
     .section = "top",
     .type = KeyType::map,
     .required = true,
     .help = "Lattice spacing and kernel; see below."},
    {.key = "materials",
     .section = "top",
     .type = KeyType::map,
     .required = true,
     .allowed = "1 to 250 entries",
     .help = "The fluids, by name; see below."},
    {.key = "fill",
     .section = "top",
     .type = KeyType::list,
     .required = true,
     .allowed = "at least one entry",
     .help = "Blocks of the domain filled with particles of one material; see below."},
    {.key = "physics",
     .section = "top",
     .type = KeyType::map,
     .default_text = "all defaults",
     .help = "Gravity, density and viscosity models; see below."},
    {.key = "detonation",
     .section = "top",
     .type = KeyType::map,
     .default_text = "all defaults",
     .help = "Shock stage only: how the explosive is detonated; see below."},
    {.key = "time",
     .section = "top",
     .type = KeyType::map,
     .required = true,
     .default_text = "*required* (for `end`)",
     .help = "End time and time-step control; see below."},
    {.key = "decomposition",
     .section = "top",
     .type = KeyType::map,
     .default_text = "all defaults",
     .help = "How the domain is shared among MPI ranks; see below."},
    {.key = "output",
     .section = "top",
     .type = KeyType::map,
     .default_text = "all defaults",
     .help = "Output intervals; see below."},
    {.key = "checkpoint",
     .section = "top",
     .type = KeyType::map,
     .default_text = "all defaults",
     .help = "When to write checkpoints for a restart; see below."},
    {.key = "gauges",
     .section = "top",
     .type = KeyType::list,
     .default_text = "none",
     .help = "Pressure gauges at fixed points, written to `gauges.csv`; see below."},
    {.key = "refinement",
     .section = "top",
     .type = KeyType::map,
     .default_text = "none",
     .help = "Bubble stage: adaptive particle resolution (split and merge); see below."},
    {.key = "transition",
     .section = "top",
     .type = KeyType::map,
     .default_text = "none",
     .help = "Shock stage, 3D: detect the hand-over to the bubble stage; see below."},
    {.key = "charge",
     .section = "top",
     .type = KeyType::map,
     .default_text = "none",
     .help =
         "Bubble stage, 2D or 3D: an explosion run, the charge's shock stage first; see below."},
    {.key = "domain.lo",
     .section = "domain",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .help = "Lower corner of the domain box."},
    {.key = "domain.hi",
     .section = "domain",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "`hi > lo` along every axis",
     .help = "Upper corner of the domain box."},
    {.key = "domain.geometry",
     .section = "domain",
     .type = KeyType::choice,
     .choices = "planar|cylindrical|spherical",
     .dflt_choice = "planar",
     .help = "1D shock stage only: x is the radius of a cylinder or sphere about x = 0 (each "
             "particle a shell; docs/theory.md \"1D cylinder and sphere\"). Needs `domain.lo: [0]` "
             "and `walls.x_lo: free_slip` (the centre). Energies, the charge mass and the "
             "transition's gas volume are those of the whole cylinder (per metre) or sphere."},
    {.key = "domain.walls",
     .section = "domain",
     .type = KeyType::map,
     .default_text = "all `free_slip`",
     .allowed = "keys `x_lo`, `x_hi`, and `y_lo`, `y_hi` (D ≥ 2), `z_lo`, `z_hi` (D = 3)",
     .help = "The boundary condition on each face of the box."},
    {.key = "domain.walls.<face>",
     .section = "domain",
     .type = KeyType::choice,
     .choices = "free_slip|no_slip|none",
     .dflt_choice = "free_slip",
     .help = "`free_slip`: mirror wall (thesis eqs. 2.31–2.32), ghost particles reflected across "
             "the face with the normal velocity reversed. `no_slip`: mirror wall with the whole "
             "velocity reversed. `none`: an open face; a particle that leaves the domain through "
             "it stops the run (exit code 3)."},
    {.key = "particles.spacing",
     .section = "particles",
     .type = KeyType::number,
     .unit = "m",
     .required = true,
     .lo = 0.0,
     .lo_open = true,
     .also = "at most 2·10⁹ lattice sites in the domain",
     .help = "Initial particle spacing dx of the lattice the fill blocks are filled on."},
    {.key = "particles.kernel",
     .section = "particles",
     .type = KeyType::choice,
     .choices = "gaussian|wendland_c2|cubic_spline",
     .dflt_choice = "gaussian",
     .help =
         "Smoothing kernel. `gaussian`: renormalised Gaussian with support 3h (thesis eq. 2.19); "
         "`wendland_c2`: Wendland C2, support 2h; `cubic_spline`: cubic B-spline, support 2h."},
    {.key = "particles.h_over_spacing",
     .section = "particles",
     .type = KeyType::number,
     .dflt = kCase.h_over_spacing,
     .lo = 0.5,
     .hi = 3.0,
     .help = "Smoothing length h as a multiple of the spacing: h = `h_over_spacing` × `spacing`."},
    {.key = "particles.h_floor",
     .section = "particles",
     .type = KeyType::number,
     .dflt = kCase.h_floor,
     .lo = 0.0,
     .hi = 1.0,
     .default_text = "`0` (none)",
     .help = "Shock stage only: the variable smoothing length never falls below `h_floor` × h0 (h0 "
             "= `h_over_spacing` × `spacing`). For 1D spheres, whose water shells thin as 1/r² "
             "round the expanding products; 0.5 leaves shock compression (ρ/ρ0 < 2) untouched."},
    {.key = "materials.<name>",
     .section = "materials",
     .type = KeyType::map,
     .required = true,
     .allowed = "a name of your choice",
     .help = "One material; its keys below."},
    {.key = "materials.<name>.phase",
     .section = "materials",
     .type = KeyType::choice,
     .choices = "liquid|gas",
     .dflt_choice = "liquid",
     .help = "The phase: particles of different phases feel the interface terms; `bubble.csv` "
             "describes the gas."},
    {.key = "materials.<name>.density",
     .section = "materials",
     .type = KeyType::number,
     .unit = "kg/m^3",
     .required = true,
     .lo = 0.0,
     .lo_open = true,
     .help = "Reference density ρ0."},
    {.key = "materials.<name>.eos",
     .section = "materials",
     .type = KeyType::choice,
     .choices = "tait|polytropic|jwl|mie_gruneisen|polynomial",
     .dflt_choice = "tait",
     .help = "Equation of state. `tait`: weakly compressible Tait (both stages; for a gas with "
             "`reference_pressure: P_Rmax` it is the thesis's gas law 2.45). `polytropic`: the "
             "adiabatic gas p = P (ρ/ρ0)^κ (both stages). `jwl`, `mie_gruneisen`, `polynomial`: "
             "shock stage only (`stage: shock`; an error otherwise). Each has its own keys below; "
             "keys of another EOS are errors."},
    {.key = "materials.<name>.dynamic_viscosity",
     .section = "materials",
     .type = KeyType::number,
     .unit = "Pa s",
     .dflt = 0.0,
     .lo = 0.0,
     .help =
         "`eos: tait` and `polytropic`: Dynamic viscosity η. Used by the `hu_adams` viscosity "
         "model and, with it, by the viscous time-step limit; the `monaghan` model ignores it."},
    {.key = "materials.<name>.sound_speed",
     .section = "materials.tait",
     .type = KeyType::number,
     .unit = "m/s",
     .required = true,
     .lo = 0.0,
     .lo_open = true,
     .default_text = "*required* unless `reference_pressure`",
     .help = "Artificial sound speed c0 of the Tait EOS. Choose it at least 10× the largest "
             "expected flow speed (for a dam break of height H: c0 > 10 √(2 g H)) so density "
             "varies by less than 1 %. It sets the acoustic time step."},
    {.key = "materials.<name>.reference_pressure",
     .section = "materials.tait",
     .type = KeyType::number,
     .unit = "Pa",
     .lo = 0.0,
     .lo_open = true,
     .default_text = "– (instead of `sound_speed`)",
     .help = "The Tait pressure scale P0 (thesis eq. 2.41); c0 = √(γ P0/ρ0). Give one of "
             "`sound_speed` and `reference_pressure`, not both."},
    {.key = "materials.<name>.gamma",
     .section = "materials.tait",
     .type = KeyType::number,
     .dflt = 7.0,
     .lo = 1.0,
     .hi = 20.0,
     .alt_when = "gas",
     .alt = 1.4,
     .default_text = "`7` (liquid), `1.4` (gas)",
     .help = "Tait exponent γ."},
    {.key = "materials.<name>.background_pressure",
     .section = "materials.tait",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = 0.0,
     .help = "Constant p_b added to the Tait pressure."},
    {.key = "materials.<name>.cavitation_pressure",
     .section = "materials.tait",
     .type = KeyType::number_or_off,
     .unit = "Pa",
     .dflt = kWaterVapourPressure20C,
     .default_text = "`2339` in an explosion case (a `charge:` section), `off` otherwise",
     .allowed = "below `background_pressure`; liquids of the bubble stage",
     .help =
         "The cavitation cut-off: a liquid cannot hold tension, so where the Tait pressure falls "
         "below this absolute pressure (the vapour pressure: 2,339 Pa for water at 20 °C) the "
         "particle's pressure is this value (the one-fluid cut-off of underwater-explosion codes, "
         "Bleich & Sandler 1970; docs/theory.md \"Bubble-stage equations of state\", the "
         "cavitation cut-off); its density stays the EOS's. The forces, gauges and output see the "
         "cut pressure; `bubble.csv`'s `cavitating` column counts the particles cut at each row. "
         "In an explosion run the water around the bubble at its maximum radius sits a few kPa "
         "above it (the gas's P(Rmax), 6.6 kPa for 55 g at 3.5 m) and falls below it after the "
         "collapse. `off`: no cut-off. An error in the shock stage (its water is Mie–Grüneisen)."},
    {.key = "materials.<name>.pressure",
     .section = "materials.polytropic",
     .type = KeyType::number,
     .unit = "Pa",
     .required = true,
     .lo = 0.0,
     .lo_open = true,
     .help = "P, the pressure at the reference density ρ0 (`density`)."},
    {.key = "materials.<name>.exponent",
     .section = "materials.polytropic",
     .type = KeyType::number,
     .dflt = kGas.kappa,
     .lo = 0.0,
     .hi = 20.0,
     .lo_open = true,
     .help = "κ (1.25: TNT detonation products, the 3.75 = 3κ of eq. 2.43)."},
    {.key = "materials.<name>.A",
     .section = "materials.jwl",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = kJwl.A,
     .lo = 0.0,
     .lo_open = true,
     .help = "JWL A."},
    {.key = "materials.<name>.B",
     .section = "materials.jwl",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = kJwl.B,
     .help = "JWL B."},
    {.key = "materials.<name>.R1",
     .section = "materials.jwl",
     .type = KeyType::number,
     .dflt = kJwl.R1,
     .lo = 0.0,
     .lo_open = true,
     .help = "JWL R1."},
    {.key = "materials.<name>.R2",
     .section = "materials.jwl",
     .type = KeyType::number,
     .dflt = kJwl.R2,
     .lo = 0.0,
     .lo_open = true,
     .help = "JWL R2."},
    {.key = "materials.<name>.omega",
     .section = "materials.jwl",
     .type = KeyType::number,
     .dflt = kJwl.omega,
     .lo = 0.0,
     .lo_open = true,
     .help = "JWL ω (the products tend to an ideal gas with γ = 1 + ω as they expand)."},
    {.key = "materials.<name>.e0",
     .section = "materials.jwl",
     .type = KeyType::number,
     .unit = "J/kg",
     .dflt = kJwl.e0,
     .lo = 0.0,
     .help = "Chemical energy per unit mass released when a particle detonates (TNT: 4.29 MJ/kg = "
             "7.0 GJ/m³ at 1630 kg/m³)."},
    {.key = "materials.<name>.detonation_velocity",
     .section = "materials.jwl",
     .type = KeyType::number,
     .unit = "m/s",
     .dflt = kJwl.D,
     .lo = 0.0,
     .lo_open = true,
     .help = "Speed D of the programmed burn front."},
    {.key = "materials.<name>.C",
     .section = "materials.mie_gruneisen",
     .type = KeyType::number,
     .unit = "m/s",
     .dflt = kMg.C,
     .lo = 0.0,
     .lo_open = true,
     .help = "Bulk sound speed C (intercept of the Us–up Hugoniot)."},
    {.key = "materials.<name>.S1",
     .section = "materials.mie_gruneisen",
     .type = KeyType::number,
     .dflt = kMg.S1,
     .help = "Hugoniot slope S1."},
    {.key = "materials.<name>.S2",
     .section = "materials.mie_gruneisen",
     .type = KeyType::number,
     .dflt = kMg.S2,
     .help = "S2."},
    {.key = "materials.<name>.S3",
     .section = "materials.mie_gruneisen",
     .type = KeyType::number,
     .dflt = kMg.S3,
     .help = "S3."},
    {.key = "materials.<name>.gamma0",
     .section = "materials.mie_gruneisen",
     .type = KeyType::number,
     .dflt = kMg.gamma0,
     .lo = 0.0,
     .help = "Grüneisen γ0."},
    {.key = "materials.<name>.a",
     .section = "materials.mie_gruneisen",
     .type = KeyType::number,
     .dflt = kMg.a,
     .lo = 0.0,
     .help = "First-order volume correction a to γ0."},
    {.key = "materials.<name>.A1",
     .section = "materials.polynomial",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = kPoly.A1,
     .lo = 0.0,
     .lo_open = true,
     .help = "A1 (= ρ0c0²)."},
    {.key = "materials.<name>.A2",
     .section = "materials.polynomial",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = kPoly.A2,
     .help = "A2."},
    {.key = "materials.<name>.A3",
     .section = "materials.polynomial",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = kPoly.A3,
     .help = "A3."},
    {.key = "materials.<name>.B0",
     .section = "materials.polynomial",
     .type = KeyType::number,
     .dflt = kPoly.B0,
     .lo = 0.0,
     .help = "B0."},
    {.key = "materials.<name>.B1",
     .section = "materials.polynomial",
     .type = KeyType::number,
     .dflt = kPoly.B1,
     .help = "B1."},
    {.key = "fill[k]",
     .section = "fill",
     .type = KeyType::map,
     .required = true,
     .help = "One entry: a block, or a circle/sphere cut out of earlier blocks."},
    {.key = "fill[k].material",
     .section = "fill",
     .type = KeyType::name,
     .required = true,
     .allowed = "a name under `materials`",
     .help = "The material of the block's particles."},
    {.key = "fill[k].shape",
     .section = "fill",
     .type = KeyType::choice,
     .choices = "block|circle|sphere",
     .dflt_choice = "block",
     .allowed = "`block`, `circle` (2D), `sphere` (3D)",
     .help = "What the entry fills (above)."},
    {.key = "fill[k].lo",
     .section = "fill",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "inside the domain",
     .help = "Lower corner of the block."},
    {.key = "fill[k].hi",
     .section = "fill",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "`hi > lo` along every axis, inside the domain",
     .help = "Upper corner of the block."},
    {.key = "fill[k].initial_pressure",
     .section = "fill",
     .type = KeyType::choice,
     .choices = "hydrostatic|zero",
     .dflt_choice = "hydrostatic",
     .help = "Initial pressure of the block's particles. `hydrostatic`: p = ρ0 g·(x − x_top) + "
             "p_b, x_top the corner of the block highest against gravity (the density follows from "
             "the EOS); `zero`: p = p_b, ρ = ρ0. Velocities start at zero."},
    {.key = "fill[k].centre",
     .section = "fill",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .default_text = "*required* for a circle/sphere",
     .allowed = "inside an earlier block",
     .help = "Centre of the circle/sphere."},
    {.key = "fill[k].radius",
     .section = "fill",
     .type = KeyType::number,
     .unit = "m",
     .required = true,
     .lo = 0.0,
     .lo_open = true,
     .default_text = "*required* for a circle/sphere",
     .help = "Its radius. `lo`, `hi` and `initial_pressure` are not used by a circle/sphere "
             "(`initial_pressure` is an error)."},
    {.key = "fill[k].inner_pressure",
     .section = "fill",
     .type = KeyType::choice,
     .choices = "equilibrium|absolute",
     .dflt_choice = "equilibrium",
     .help = "What a circle/sphere's own pressure means (above): `equilibrium`, a bubble at rest "
             "in balance (its EOS's reference-state pressure plus the block's hydrostatic pressure "
             "at the centre and the Laplace jump); `absolute`, its EOS's reference-state pressure "
             "as an absolute pressure (an explosion bubble at Rmax)."},
    {.key = "fill[k].liquid_pressure",
     .section = "fill",
     .type = KeyType::choice,
     .choices = "uniform|rayleigh",
     .dflt_choice = "uniform",
     .allowed = "`uniform`, `rayleigh` (sphere only)",
     .help =
         "A sphere's surroundings. `uniform`: the particles around it keep their block's pressure. "
         "`rayleigh`: the particles of the block around its centre, outside the sphere, start in "
         "the pressure field of the bubble at rest in an unbounded liquid at rest, p(x) = p_∞(x) + "
         "(p_L − p_∞(x_c)) R/r + (ρ_in − ρ_l) g·(x − x_c) (R/r)³, with p_∞ the block's "
         "(hydrostatic) pressure, x_c the centre, r = \\|x − x_c\\|, p_L = p_B(x_c) − (D − 1) σ/R "
         "the liquid's pressure at the interface (Rayleigh–Plesset's boundary condition, eq. 2.44, "
         "at R′ = 0) and p_B the sphere's pressure at its centre (`inner_pressure`). The first "
         "term is the potential flow of eq. 2.44; the second, which is zero without gravity, makes "
         "the pressure continuous all round the interface where the bubble's own hydrostatic "
         "gradient (ρ_in) differs from the liquid's (ρ_l) — at most (ρ_l − ρ_in) g R at the poles "
         "(5.2 kPa for the 55 g bubble), ×(R/r)³ away from it. Both solve Laplace's equation, as "
         "the pressure of a liquid at rest must. The pressure is then continuous at the interface, "
         "as in the Rayleigh–Plesset state the bubble starts from "
         "(`inputs/bubble_collapse_rp.yaml`, `inputs/bubble_collapse_depth.yaml`)."},
    {.key = "physics.gravity",
     .section = "physics",
     .type = KeyType::vector,
     .unit = "m/s^2",
     .default_text = "all zero",
     .help = "Body acceleration, e.g. `[0.0, -9.81]` in 2D."},
    {.key = "physics.density",
     .section = "physics",
     .type = KeyType::choice,
     .choices = "continuity|summation",
     .dflt_choice = "continuity",
     .help = "How density evolves: `continuity` integrates the continuity equation; `summation` "
             "recomputes it each step from the particle number density σ_i = Σ_j W_ij, V_i = "
             "1/σ_i, ρ_i = m_i σ_i (Hu & Adams 2006; thesis eqs. 2.22–2.24)."},
    {.key = "physics.viscosity",
     .section = "physics",
     .type = KeyType::map,
     .default_text = "all defaults",
     .help = "The viscosity model and its parameters."},
    {.key = "physics.viscosity.model",
     .section = "physics",
     .type = KeyType::choice,
     .choices = "monaghan|hu_adams|none",
     .dflt_choice = "monaghan",
     .help =
         "`monaghan`: artificial viscosity (thesis eqs. 2.26–2.28) with `alpha`, `beta`; "
         "`hu_adams`: physical viscosity η of each material (thesis eq. 2.29); `none`: inviscid."},
    {.key = "physics.viscosity.alpha",
     .section = "physics",
     .type = KeyType::number,
     .dflt = kCase.av_alpha,
     .lo = 0.0,
     .alt_when = "shock stage",
     .alt = 1.0,
     .help = "Monaghan α (linear term)."},
    {.key = "physics.viscosity.beta",
     .section = "physics",
     .type = KeyType::number,
     .dflt = kCase.av_beta,
     .lo = 0.0,
     .alt_when = "shock stage",
     .alt = 10.0,
     .help = "Monaghan β (quadratic term)."},
    {.key = "physics.viscosity.epsilon",
     .section = "physics",
     .type = KeyType::number,
     .dflt = kCase.av_epsilon,
     .lo = 1e-06,
     .hi = 1.0,
     .alt_when = "shock stage",
     .alt = 0.1,
     .help = "ε in the r² + (ε h)² denominators of eqs. 2.28 and 2.29, which keep them finite as "
             "particles approach."},
    {.key = "physics.momentum_reference_pressure",
     .section = "physics",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = kCase.momentum_reference_pressure,
     .help = "Bubble stage: a pressure subtracted from every particle's pressure in the momentum "
             "equation only (the EOS, the output and the gauges keep the full pressure). A "
             "constant ambient pressure in the water EOS (`background_pressure`, e.g. P_atm for "
             "the modified Tait form 2.42) pushes a free surface outward unless this equals it "
             "(docs/theory.md \"Background pressure in the momentum equation\"; "
             "`Hydrostatic.AmbientPressureNeedsTheMomentumReference`: with 101,325 Pa in both the "
             "tank stays at rest exactly as without, without it the surface moves at 3.8 m/s "
             "within 0.1 s). Pressure differences, and so a bubble's interface balance, are "
             "unchanged. The default 0 is the thesis's form."},
    {.key = "physics.interface_sharpness",
     .section = "physics",
     .type = KeyType::number,
     .dflt = kCase.interface_sharpness,
     .lo = 0.0,
     .hi = 1.0,
     .help = "Coefficient of the interface sharpness force between particles of different phases "
             "(thesis eq. 2.33), a repulsion ∝ \\|p\\| that keeps the phases from mixing. "
             "Two-phase cases only."},
    {.key = "physics.surface_tension",
     .section = "physics",
     .type = KeyType::number,
     .unit = "N/m",
     .dflt = kCase.surface_tension,
     .lo = 0.0,
     .default_text = "`0` (off)",
     .help = "Surface tension coefficient σ (continuum surface force in the form of Adami, Hu & "
             "Adams 2010; docs/theory.md). Needs a liquid and a gas. Adds the capillary time-step "
             "limit 0.25 √(ρ_min h³/(2π σ))."},
    {.key = "detonation.mode",
     .section = "detonation",
     .type = KeyType::choice,
     .choices = "programmed|instantaneous",
     .dflt_choice = "programmed",
     .help = "`programmed`: a burn front leaves `point` at t = 0 and travels at the material's "
             "`detonation_velocity`; a particle it reaches becomes detonation products and "
             "receives its chemical energy e0. `instantaneous`: every explosive particle becomes "
             "products at t = 0, at its initial density (constant-volume detonation, p = p_JWL(ρ0, "
             "e0), 8.38 GPa for TNT)."},
    {.key = "detonation.point",
     .section = "detonation",
     .type = KeyType::vector,
     .unit = "m",
     .default_text = "`domain.lo`",
     .allowed = "inside the domain",
     .help = "Initiation point of the programmed burn (the front is the sphere of radius D t about "
             "it; in 1D a point at a face gives a plane wave). Read, and ignored, in the "
             "instantaneous mode."},
    {.key = "detonation.burn_width",
     .section = "detonation",
     .type = KeyType::number,
     .dflt = kCase.burn_width,
     .lo = 0.0,
     .lo_open = true,
     .help = "Width w of the pressure ramp behind the front, in particle spacings: a products "
             "particle has p = F p_JWL with F = max(F1, F2) in [0, 1], F1 = (D t − r)/(w dx) "
             "(Wilkins 1964, as LS-DYNA's programmed burn)."},
    {.key = "detonation.compression_burn",
     .section = "detonation",
     .type = KeyType::boolean,
     .dflt = static_cast<double>(kCase.compression_burn),
     .help =
         "Also burn a particle that the arriving wave compresses (ρ > ρ0) before the front reaches "
         "it, with F2 = (1 − ρ0/ρ)/(1 − ρ0/ρ_CJ) (the beta burn). Without it the unburnt particles "
         "just ahead of the front (which have no pressure) are rammed by the products leaking "
         "through the kernel and the front carries spurious spikes (docs/validation.md)."},
    {.key = "transition.depth",
     .section = "transition",
     .type = KeyType::number,
     .unit = "m",
     .required = true,
     .lo = 0.0,
     .help = "Depth of the charge below the free surface (P_ref = P_atm + ρ g D, the empirical "
             "Rmax and period)."},
    {.key = "transition.tolerance",
     .section = "transition",
     .type = KeyType::number,
     .dflt = kTransition.tolerance,
     .lo = 0.0,
     .hi = 1.0,
     .lo_open = true,
     .hi_open = true,
     .help = "Relative distance to the K1 law that fires the transition."},
    {.key = "transition.k1",
     .section = "transition",
     .type = KeyType::number,
     .unit = "Pa (kg/m^3)^-1.25",
     .dflt = kTransition.k1,
     .lo = 0.0,
     .lo_open = true,
     .help =
         "K1 of the gas law (back-computed from the thesis's transition states; docs/theory.md)."},
    {.key = "transition.symmetry",
     .section = "transition",
     .type = KeyType::choice,
     .choices = "1|2|4|8",
     .dflt_choice = "1",
     .help = "The domain is this fraction of the charge's surroundings (symmetry planes as mirror "
             "walls through the charge centre: 8 for an octant); the products' volume and the "
             "charge mass are multiplied by it. Must be 1 with `domain.geometry: spherical` (the "
             "sphere is the whole charge)."},
    {.key = "transition.rmax",
     .section = "transition",
     .type = KeyType::choice,
     .choices = "keller_miksis|rayleigh_plesset|empirical|mean",
     .dflt_choice = "keller_miksis",
     .help = "Which Rmax the bubble stage starts from: Keller–Miksis from (P0, R0) at rest (the "
             "default: within 1.3 % of the empirical Rmax on the resolved transition state, "
             "docs/theory.md), the incompressible Rayleigh–Plesset (2.44), the empirical value, or "
             "the mean of (2.44) and the empirical value (the thesis §2.6)."},
    {.key = "transition.atmospheric_pressure",
     .section = "transition",
     .type = KeyType::number,
     .unit = "Pa",
     .dflt = kTransition.atmospheric_pressure,
     .lo = 0.0,
     .help = "P_atm."},
    {.key = "transition.gravity",
     .section = "transition",
     .type = KeyType::number,
     .unit = "m/s^2",
     .dflt = kTransition.gravity,
     .lo = 0.0,
     .help = "g of P_ref."},
    {.key = "charge.mass",
     .section = "charge",
     .type = KeyType::number,
     .unit = "kg",
     .required = true,
     .lo = 0.0,
     .lo_open = true,
     .help = "TNT mass W."},
    {.key = "charge.centre",
     .section = "charge",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "in the domain, in a liquid block",
     .help = "Bubble centre in this case's domain. On a face (a mirror wall as a symmetry plane) a "
             "half or an octant of the bubble is modelled."},
    {.key = "charge.gas",
     .section = "charge",
     .type = KeyType::name,
     .required = true,
     .allowed = "a `phase: gas` material",
     .help = "The material the bubble is filled with."},
    {.key = "charge.tolerance",
     .section = "charge",
     .type = KeyType::number,
     .dflt = kTransition.tolerance,
     .lo = 0.0,
     .hi = 1.0,
     .lo_open = true,
     .hi_open = true,
     .help = "As `transition.tolerance`."},
    {.key = "charge.k1",
     .section = "charge",
     .type = KeyType::number,
     .unit = "Pa (kg/m^3)^-1.25",
     .dflt = kTransition.k1,
     .lo = 0.0,
     .lo_open = true,
     .help = "As `transition.k1`."},
    {.key = "charge.rmax",
     .section = "charge",
     .type = KeyType::choice,
     .choices = "keller_miksis|rayleigh_plesset|empirical|mean",
     .dflt_choice = "keller_miksis",
     .help = "As `transition.rmax`."},
    {.key = "charge.bubble_start",
     .section = "charge",
     .type = KeyType::choice,
     .choices = "rmax|transition",
     .dflt_choice = "rmax",
     .help = "Where the bubble stage starts: `rmax`, the sized bubble at its maximum at rest (the "
             "thesis's §2.6); `transition`, at t* from the shock stage's state "
             "(transition_profile.csv mapped onto the particles: the bubble of radius R0 grows "
             "in the bubble stage; the charge region must be refined, `refinement.regions`). "
             "Experimental: the expansion is not validated yet."},
    {.key = "charge.shock",
     .section = "charge",
     .type = KeyType::map,
     .default_text = "all defaults",
     .help = "The numerics of the charge's 1D spherical shock stage."},
    {.key = "charge.shock.shells",
     .section = "charge",
     .type = KeyType::integer,
     .dflt = static_cast<double>(kCharge.shock_shells),
     .lo = 4.0,
     .hi = 1e6,
     .allowed = "4 to 10⁶",
     .help = "Shells across the charge radius: the shock stage's spacing is the charge radius / "
             "`shells`, so that the charge's edge falls between two shells and its lattice mass is "
             "the charge's to −1/(4 shells²)."},
    {.key = "charge.shock.kernel",
     .section = "charge",
     .type = KeyType::choice,
     .choices = "gaussian|wendland_c2|cubic_spline",
     .dflt_choice = "gaussian",
     .help = "As `particles.kernel`, for the shock stage."},
    {.key = "charge.shock.h_over_spacing",
     .section = "charge",
     .type = KeyType::number,
     .dflt = kCharge.shock_h_over_spacing,
     .lo = 0.5,
     .hi = 3.0,
     .help = "As `particles.h_over_spacing`, for the shock stage."},
    {.key = "charge.shock.h_floor",
     .section = "charge",
     .type = KeyType::number,
     .dflt = kCharge.shock_h_floor,
     .lo = 0.0,
     .hi = 1.0,
     .help = "As `particles.h_floor`: 0.5 leaves the shock compression (ρ/ρ0 < 2) untouched."},
    {.key = "charge.shock.radius",
     .section = "charge",
     .type = KeyType::number,
     .dflt = kCharge.shock_radius,
     .lo = 2.0,
     .lo_open = true,
     .also = "`shells` × `radius` ≤ 2·10⁹",
     .help = "The shock stage's domain radius, in charge radii: the reflection from its outer wall "
             "returns long after the transition."},
    {.key = "charge.shock.cfl",
     .section = "charge",
     .type = KeyType::number,
     .dflt = kCharge.shock_cfl,
     .lo = 0.0,
     .hi = 2.0,
     .lo_open = true,
     .help = "As `time.cfl`, for the shock stage."},
    {.key = "charge.shock.end",
     .section = "charge",
     .type = KeyType::number,
     .unit = "s",
     .lo = 0.0,
     .lo_open = true,
     .default_text = "2·10⁻³ (W / 0.0602 kg)^(1/3)",
     .help = "The latest end of the shock stage (the transition ends it first; a run that reaches "
             "this time without it stops with an error). The default scales the 2 ms of the "
             "thesis's 60.2 g charge (CASE 1) as W^(1/3)."},
    {.key = "time.end",
     .section = "time",
     .type = KeyType::number,
     .unit = "s",
     .required = true,
     .lo = 0.0,
     .lo_open = true,
     .help = "Simulated end time."},
    {.key = "time.cfl",
     .section = "time",
     .type = KeyType::number,
     .dflt = kCase.cfl,
     .lo = 0.0,
     .hi = 2.0,
     .lo_open = true,
     .help = "C, the acoustic Courant number."},
    {.key = "time.force_factor",
     .section = "time",
     .type = KeyType::number,
     .dflt = kCase.force_factor,
     .lo = 0.0,
     .hi = 2.0,
     .lo_open = true,
     .help = "F, the factor of the force (acceleration) limit."},
    {.key = "time.viscous_factor",
     .section = "time",
     .type = KeyType::number,
     .dflt = kCase.viscous_factor,
     .lo = 0.0,
     .hi = 1.0,
     .lo_open = true,
     .help =
         "V, the factor of the viscous limit (only with a non-zero η and the `hu_adams` model)."},
    {.key = "time.max_steps",
     .section = "time",
     .type = KeyType::integer,
     .dflt = static_cast<double>(kCase.max_steps),
     .lo = 0.0,
     .hi = 1e12,
     .allowed = "0 to 10¹²",
     .help = "Stop after this many steps even before `end`; 0 means no limit."},
    {.key = "time.scheme",
     .section = "time",
     .type = KeyType::choice,
     .choices = "predictor_corrector|position_verlet",
     .dflt_choice = "predictor_corrector",
     .help = "Time integration: the thesis's modified predictor–corrector (2.34–2.35; two force "
             "evaluations a step), or position Verlet (drift-kick-drift, one evaluation a step: "
             "half the cost; bubble stage with `physics.density: summation` only; docs/theory.md "
             "\"Time integration\")."},
    {.key = "time.stop_at",
     .section = "time",
     .type = KeyType::choice,
     .choices = "end|rebound",
     .dflt_choice = "end",
     .help = "`rebound`: end the run once the bubble has passed its second volume maximum (the end "
             "of the first rebound; the volume 1 % of V0 below that maximum after rising 5 % of V0 "
             "above the first minimum), at the latest at `time.end`. Follows `bubble.csv`, so it "
             "needs a gas and `output.bubble: true`; a restart re-reads `bubble.csv`. The log line "
             "gives the minimum and the maximum."},
    {.key = "time.reorder_every",
     .section = "time",
     .type = KeyType::integer,
     .dflt = static_cast<double>(kCase.reorder_every),
     .lo = 1.0,
     .hi = 1e6,
     .allowed = "1 to 10⁶",
     .help = "Steps between re-sorting the particles in memory along the cell order, for cache "
             "locality. Does not change the results."},
    {.key = "decomposition.weights",
     .section = "decomposition",
     .type = KeyType::choice,
     .choices = "neighbours|uniform",
     .dflt_choice = "neighbours",
     .help = "What a particle weighs in the cut and in the load: its neighbour count in the last "
             "force pass (the pair work it costs), or 1 (the particle count). Until the first "
             "force pass (at the start and after a restart) every particle weighs 1."},
    {.key = "decomposition.rebalance_threshold",
     .section = "decomposition",
     .type = KeyType::number,
     .dflt = kCase.rebalance_threshold,
     .lo = 1.0,
     .lo_open = true,
     .help = "Re-cut the boxes when the largest rank load (the sum of its particles' weights) "
             "exceeds this multiple of the mean. Logged when it happens."},
    {.key = "decomposition.rebalance_every",
     .section = "decomposition",
     .type = KeyType::integer,
     .dflt = static_cast<double>(kCase.rebalance_every),
     .lo = 1.0,
     .hi = 1e6,
     .allowed = "1 to 10⁶",
     .help = "Steps between load checks."},
    {.key = "output.interval",
     .section = "output",
     .type = KeyType::number,
     .unit = "s",
     .lo = 0.0,
     .lo_open = true,
     .default_text = "`time.end` / 10",
     .help = "Simulated time between field files (`<case>_NNNNNN.h5`). The initial state and the "
             "final state are always written. At least `time.end` / 10^7."},
    {.key = "output.diagnostics_interval",
     .section = "output",
     .type = KeyType::number,
     .unit = "s",
     .lo = 0.0,
     .lo_open = true,
     .default_text = "`output.interval` / 10",
     .help = "Simulated time between rows of the diagnostics tables (`front.csv`, `bubble.csv`). "
             "At least `time.end` / 10^7."},
    {.key = "output.progress_seconds",
     .section = "output",
     .type = KeyType::number,
     .unit = "s",
     .dflt = kCase.progress_seconds,
     .lo = 0.0,
     .lo_open = true,
     .help = "Wall-clock seconds between progress lines (step, t, dt and its limiting criterion, "
             "particle-steps/s, ETA). `--quiet` turns them off."},
    {.key = "output.dam_front",
     .section = "output",
     .type = KeyType::boolean,
     .dflt = static_cast<double>(kCase.dam_front),
     .help = "Write `front.csv` with the dam-break surge front and column height."},
    {.key = "output.energy",
     .section = "output",
     .type = KeyType::boolean,
     .default_text = "`true` in the shock stage, `false` in the bubble stage",
     .help = "Write the energy budget. Shock stage, `energy.csv`: kinetic, internal, chemical "
             "released, total and its drift. Bubble stage, `bubble_energy.csv`: the liquid's "
             "and the gas's kinetic "
             "energy, the gas's internal energy, the liquid's compression energy (the work "
             "int p/rho^2 drho from rho0, the background pressure's included), the potential "
             "energy in gravity and their total, which changes only by viscous dissipation, "
             "merges and the time integration (docs/theory.md \"Energy budget of the bubble "
             "stage\")."},
    {.key = "output.bubble",
     .section = "output",
     .type = KeyType::boolean,
     .default_text = "`true` if a fill entry is gas, else `false`",
     .help = "Write `bubble.csv` with the gas volume, centroid, rise velocity and circularity."},
    {.key = "output.bubble_symmetry",
     .section = "output",
     .type = KeyType::faces,
     .default_text = "none",
     .allowed = "`x_lo`, `x_hi`, `y_lo`, … (mirror walls)",
     .help = "The mirror walls that are symmetry planes through the bubble (a half, quarter or "
             "octant of the bubble is modelled): `bubble.csv` then describes the whole bubble, the "
             "gas particles' mirror images across each plane added (volume ×2 per plane, the "
             "centroid on the plane, 2D circularity of the whole contour)."},
    {.key = "output.bubble_material",
     .section = "output",
     .type = KeyType::name,
     .default_text = "every `phase: gas` material",
     .allowed = "a `phase: gas` material",
     .help = "The gas that `bubble.csv`, `jet.csv` and `time.stop_at: rebound` follow: a bubble "
             "below a gas layer that stands for the air above a free surface."},
    {.key = "output.jet",
     .section = "output",
     .type = KeyType::boolean,
     .dflt = static_cast<double>(kCase.jet),
     .help = "Write `jet.csv`: the bubble on its axis of symmetry, where the planes of "
             "`output.bubble_symmetry` meet (two in 3D, one in 2D): its poles, their velocities "
             "and whether the jet has pierced it (docs/input.md \"Output files\")."},
    {.key = "gauges[k]",
     .section = "gauges",
     .type = KeyType::map,
     .required = true,
     .help = "One gauge."},
    {.key = "gauges[k].name",
     .section = "gauges",
     .type = KeyType::name,
     .required = true,
     .allowed = "letters, digits, `_`, `-`, `.`; unique; not `t`",
     .help = "Column name in `gauges.csv`."},
    {.key = "gauges[k].x",
     .section = "gauges",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "inside the domain",
     .help = "Where the gauge reads."},
    {.key = "refinement.max_level",
     .section = "refinement",
     .type = KeyType::integer,
     .dflt = static_cast<double>(kRefine.max_level),
     .lo = 1,
     .hi = 7,
     .help = "The deepest level: levels 0 (the lattice of `particles.spacing`) to `max_level`, "
             "level L of spacing dx / 2^L."},
    {.key = "refinement.split",
     .section = "refinement",
     .type = KeyType::number,
     .lo = 1,
     .lo_open = true,
     .default_text = "2^(D/2)",
     .also = "below 2^D; at least 2^D × `merge`",
     .help = "A particle splits into the 2^D children of the next level when its volume exceeds "
             "`split` × the volume of the level its place asks for (the regions' level there, 0 "
             "elsewhere): a region refines the particles that enter it, and a gas that expands "
             "refines itself."},
    {.key = "refinement.merge",
     .section = "refinement",
     .type = KeyType::number,
     .lo = 0,
     .hi = 1,
     .lo_open = true,
     .hi_open = true,
     .default_text = "2^(-D/2)",
     .also = "above 2^-D",
     .help = "The 2^D children of one particle merge back into it when the volume of each is "
             "below `merge` × the volume of the level their place asks for (with half a band "
             "of hysteresis), and they are within one parent spacing of the first child."},
    {.key = "refinement.buffer",
     .section = "refinement",
     .type = KeyType::number,
     .dflt = kRefine.buffer,
     .lo = 0,
     .lo_open = true,
     .help = "Width of the band of each level l around a region, in units of the reach of a "
             "particle of level l − 1 to one of level l + 1 (K h_{l−1} + (√D/2) dx_{l−1} with "
             "the summation density, K (h_{l−1} + h_{l+1})/2 with the continuity density): a "
             "region of level 3 is wrapped in bands of levels 2 and 1, so that no particle "
             "meets one more than a level apart (docs/theory.md \"Adaptive resolution\")."},
    {.key = "refinement.every",
     .section = "refinement",
     .type = KeyType::integer,
     .dflt = static_cast<double>(kRefine.every),
     .lo = 1,
     .hi = 1e9,
     .help = "Steps between refinement passes (at the start of a step)."},
    {.key = "refinement.interface",
     .section = "refinement",
     .type = KeyType::map,
     .default_text = "none",
     .help = "Refine the particles near the gas-liquid interface (below): the region follows "
             "the interface as it moves, with bands of the coarser levels around it. Needs a "
             "gas and a liquid. A zone of more than 2·10⁹ particles at the start (2 `width` × "
             "the gas fills' surface at the level's spacing) is refused."},
    {.key = "refinement.interface.level",
     .section = "refinement",
     .type = KeyType::integer,
     .lo = 1,
     .hi = 7,
     .default_text = "`max_level`",
     .also = "at most `max_level`",
     .help = "The level of the particles within `width` of the interface. A gas particle "
             "there does not merge however much it is compressed."},
    {.key = "refinement.interface.width",
     .section = "refinement",
     .type = KeyType::number,
     .unit = "m",
     .required = true,
     .lo = 0,
     .lo_open = true,
     .also = "at least the kernel support of a level `level` − 1 particle, K h / 2^(level−1)",
     .help = "How far the level reaches from the interface: a liquid particle within `width` "
             "of the nearest gas particle, a gas particle within `width` of the nearest liquid "
             "particle that has a gas particle within its kernel support."},
    {.key = "refinement.regions",
     .section = "refinement",
     .type = KeyType::list,
     .default_text = "none",
     .help = "Regions refined to their level (below)."},
    {.key = "refinement.regions[k].shape",
     .section = "refinement",
     .type = KeyType::choice,
     .choices = "block|circle|sphere",
     .dflt_choice = "block",
     .allowed = "`block`, `circle` (2D), `sphere` (3D)",
     .help = "The region's shape."},
    {.key = "refinement.regions[k].lo",
     .section = "refinement",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "inside the domain",
     .help = "block: its lower corner (required)."},
    {.key = "refinement.regions[k].hi",
     .section = "refinement",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "inside the domain, above `lo`",
     .help = "block: its upper corner (required)."},
    {.key = "refinement.regions[k].centre",
     .section = "refinement",
     .type = KeyType::vector,
     .unit = "m",
     .required = true,
     .allowed = "inside the domain",
     .help = "circle/sphere: its centre (required)."},
    {.key = "refinement.regions[k].radius",
     .section = "refinement",
     .type = KeyType::number,
     .unit = "m",
     .required = true,
     .lo = 0,
     .lo_open = true,
     .help = "circle/sphere: its radius."},
    {.key = "refinement.regions[k].level",
     .section = "refinement",
     .type = KeyType::integer,
     .lo = 1,
     .hi = 7,
     .default_text = "`max_level`",
     .also = "at most `max_level`",
     .help = "The level of the particles inside the region."},
    {.key = "checkpoint.every",
     .section = "checkpoint",
     .type = KeyType::text,
     .unit = "steps or s",
     .default_text = "`off`",
     .allowed = "`\"<n> steps\"`, `\"<t> s\"`, `off`",
     .help = "Write a checkpoint after every step whose number is a multiple of n (`every: 500 "
             "steps`), or after the step that passes each multiple of t seconds of simulated time "
             "(`every: 0.01 s`). Both are functions of the step and the time alone, so a restarted "
             "run writes its checkpoints where the uninterrupted run would have. A number without "
             "a unit is refused."},
    {.key = "checkpoint.wall_seconds",
     .section = "checkpoint",
     .type = KeyType::number,
     .unit = "s",
     .dflt = kCase.checkpoint_wall_seconds,
     .lo = 0.0,
     .help = "Write a checkpoint when this much wall-clock time has passed since the last one (or "
             "since the start); 0: off. The ranks agree on it after every step."},
    {.key = "checkpoint.keep",
     .section = "checkpoint",
     .type = KeyType::integer,
     .dflt = static_cast<double>(kCase.checkpoint_keep),
     .lo = 1.0,
     .hi = 1e6,
     .allowed = "1 to 10⁶",
     .help = "Keep only the newest this many checkpoints in the output folder (older ones are "
             "deleted after each new one is complete; checkpoints of later steps, left by an "
             "earlier longer run, are not touched)."},
};

/// `pattern` ("materials.<name>.density", "fill[k].lo") matches `path` ("materials.water.density",
/// "fill[2].lo"): `<...>` stands for one key, `[k]` for any index.
bool matches(std::string_view pattern, std::string_view path) {
  std::size_t i = 0, j = 0;
  while (i < pattern.size()) {
    if (pattern[i] == '<') {
      const std::size_t close = pattern.find('>', i);
      const std::size_t end = std::min(path.find_first_of(".[", j), path.size());
      if (close == std::string_view::npos || end == j) return false;
      i = close + 1;
      j = end;
    } else if (pattern.substr(i, 3) == "[k]") {
      if (j >= path.size() || path[j] != '[') return false;
      const std::size_t close = path.find(']', j);
      if (close == std::string_view::npos || close == j + 1) return false;
      for (std::size_t d = j + 1; d < close; ++d)
        if (path[d] < '0' || path[d] > '9') return false;
      i += 3;
      j = close + 1;
    } else {
      if (j >= path.size() || pattern[i] != path[j]) return false;
      ++i;
      ++j;
    }
  }
  return j == path.size();
}

/// A number as docs/input.md writes it: 1.2, 3.712e11, 1e-6.
std::string doc_number(double v) {
  std::string s = fmt::format("{:g}", v);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exp = s.substr(e + 1);
  const bool negative = exp[0] == '-';
  exp.erase(0, 1);
  exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
  return s.substr(0, e) + "e" + (negative ? "-" : "") + exp;
}

std::string type_words(const KeySpec& s) {
  switch (s.type) {
    case KeyType::map:
      return "map";
    case KeyType::list:
      return "list of maps";
    case KeyType::number:
      return "number";
    case KeyType::integer:
      return "integer";
    case KeyType::boolean:
      return "boolean";
    case KeyType::name:
      return "name";
    case KeyType::choice:
      return "choice";
    case KeyType::vector:
      return "D numbers";
    case KeyType::text:
      return "text";
    case KeyType::faces:
      return "list of faces";
    case KeyType::number_or_off:
      return "number or `off`";
  }
  return "";
}

bool scalar(const KeySpec& s) {
  return s.type != KeyType::map && s.type != KeyType::list;
}

std::string default_words(const KeySpec& s) {
  if (s.default_text[0] != '\0') return s.default_text;
  if (s.required) return "*required*";
  std::string d;
  switch (s.type) {
    case KeyType::boolean:
      d = s.dflt != 0 ? "`true`" : "`false`";
      break;
    case KeyType::choice:
      d = fmt::format("`{}`", s.dflt_choice);
      break;
    case KeyType::number:
    case KeyType::integer:
    case KeyType::number_or_off:
      d = fmt::format("`{}`", doc_number(s.dflt));
      break;
    default:
      break;
  }
  if (s.alt_when[0] != '\0') d += fmt::format(" ({}: `{}`)", s.alt_when, doc_number(s.alt));
  return d;
}

std::string interval_words(const KeySpec& s) {
  const bool has_lo = s.lo > -KeySpec::kInf, has_hi = s.hi < KeySpec::kInf;
  if (!has_lo && !has_hi) return "any";
  if (!has_hi) return fmt::format("{} {}", s.lo_open ? ">" : "≥", doc_number(s.lo));
  if (!has_lo) return fmt::format("{} {}", s.hi_open ? "<" : "≤", doc_number(s.hi));
  return fmt::format("{}{}, {}{}", s.lo_open ? "(" : "[", doc_number(s.lo), doc_number(s.hi),
                     s.hi_open ? ")" : "]");
}

std::string allowed_words(const KeySpec& s) {
  std::string a = s.allowed;
  if (a.empty()) switch (s.type) {
      case KeyType::number:
      case KeyType::vector:
      case KeyType::number_or_off:
        a = interval_words(s);
        break;
      case KeyType::integer:
        a = fmt::format("{} to {}", doc_number(s.lo), doc_number(s.hi));
        break;
      case KeyType::choice:
        for (const std::string& c : s.choice_list()) a += (a.empty() ? "`" : ", `") + c + "`";
        break;
      case KeyType::boolean:
        a = "`true`, `false`";
        break;
      case KeyType::name:
        a = "non-empty";
        break;
      default:
        break;
    }
  if (s.also[0] != '\0') a += (a.empty() ? "" : "; ") + std::string(s.also);
  return a;
}

}  // namespace

std::vector<std::string> KeySpec::choice_list() const {
  std::vector<std::string> out;
  std::string_view rest = choices;
  while (!rest.empty()) {
    const std::size_t bar = std::min(rest.find('|'), rest.size());
    out.emplace_back(rest.substr(0, bar));
    rest.remove_prefix(std::min(bar + 1, rest.size()));
  }
  return out;
}

std::string KeySpec::range_words() const {
  const bool has_lo = lo > -kInf, has_hi = hi < kInf;
  if (!has_lo && !has_hi) return "a number";
  if (!has_hi && lo == 0) return lo_open ? "a positive number" : "a non-negative number";
  if (!has_hi) return fmt::format("a number {} {}", lo_open ? "greater than" : ">=", lo);
  return "a number in range " + interval_words(*this);
}

std::span<const KeySpec> case_schema() {
  return kSchema;
}

const KeySpec& key_spec(std::string_view path) {
  for (const KeySpec& s : kSchema)
    if (matches(s.key, path)) return s;
  throw std::logic_error(fmt::format("{}: a key the reader reads is not in the schema", path));
}

std::vector<std::string> schema_sections() {
  std::vector<std::string> out;
  for (const KeySpec& s : kSchema)
    if (std::find(out.begin(), out.end(), s.section) == out.end()) out.emplace_back(s.section);
  return out;
}

std::string schema_table(std::string_view section) {
  std::string t =
      "| key | type | unit | default | allowed | meaning |\n| --- | --- | --- | --- | --- | --- "
      "|\n";
  for (const KeySpec& s : kSchema) {
    if (section != s.section) continue;
    const std::string unit = s.unit[0] != '\0' ? s.unit : scalar(s) ? "–" : "";
    t += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", s.key, type_words(s), unit,
                     default_words(s), allowed_words(s), s.help);
  }
  return t;
}

std::string schema_tables() {
  std::string out;
  for (const std::string& s : schema_sections())
    out += fmt::format("<!-- keys: {} -->\n{}<!-- /keys -->\n\n", s, schema_table(s));
  return out;
}

}  // namespace uwx
