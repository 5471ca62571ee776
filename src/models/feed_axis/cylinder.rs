//! The double-acting cylinder with compressible oil, and the table it drives
//! on the hydrostatic guide (one rigid moving mass).
//!
//! x is measured from the A-end: chamber A (pressure p_A, area A_A) is at
//! x = 0, chamber B at x = L; p_A pushes towards +x.

use super::params::AxisParams;
use super::variables::P_VACUUM;
use crate::autodiff::Real;

/// A chamber volume never falls below this fraction of its dead volume
/// (reached only by a trial state far beyond an end stop; keeps β/V finite).
const V_MIN_FRACTION: f64 = 1e-3;

/// Chamber volumes V_A = V_A0 + A_A·x, V_B = V_B0 + A_B·(L − x) [m³].
#[inline]
pub fn volumes<T: Real>(p: &AxisParams, x: T) -> (T, T) {
    let va = x * p.a_a + p.v_a0;
    let vb = (T::cst(p.stroke) - x) * p.a_b + p.v_b0;
    (
        va.max_c(V_MIN_FRACTION * p.v_a0),
        vb.max_c(V_MIN_FRACTION * p.v_b0),
    )
}

/// Chamber pressures limited at absolute vacuum: (p_A, p_B, cavitating).
#[inline]
pub fn clamped_pressures<T: Real>(pa: T, pb: T) -> (T, T, bool) {
    (
        pa.max_c(P_VACUUM),
        pb.max_c(P_VACUUM),
        pa.re() <= P_VACUUM || pb.re() <= P_VACUUM,
    )
}

/// Leakage flows [m³/s]: internal Q_Li = C_i·(p_A − p_B) from A to B, and
/// external Q_LeA = C_e·p_A, Q_LeB = C_e·p_B to tank (laminar gaps,
/// Hagen–Poiseuille: flow proportional to the pressure difference).
#[inline]
pub fn leakages<T: Real>(p: &AxisParams, pa: T, pb: T) -> (T, T, T) {
    ((pa - pb) * p.c_i, pa * p.c_e, pb * p.c_e)
}

/// Pressure rates from continuity with oil compressibility (V/β·ṗ = net inflow):
///
/// ```text
/// dp_A/dt = β/(V_A0 + A_A·x)     · (Q_A − A_A·v − Q_Li − Q_LeA)
/// dp_B/dt = β/(V_B0 + A_B·(L−x)) · (Q_B + A_B·v + Q_Li − Q_LeB)
/// ```
///
/// A chamber at absolute vacuum cannot fall further (cavitation: the oil
/// releases vapour and air instead).
#[inline]
pub fn pressure_rates<T: Real>(
    p: &AxisParams,
    x: T,
    v: T,
    pa_state: T,
    pb_state: T,
    q_a: T,
    q_b: T,
) -> (T, T) {
    let (pa, pb, _) = clamped_pressures(pa_state, pb_state);
    let (va, vb) = volumes(p, x);
    let (q_li, q_lea, q_leb) = leakages(p, pa, pb);
    let rate_a =
        crate::hydraulics::chamber_pressure_rate(p.beta, va, q_a - v * p.a_a - q_li - q_lea);
    let rate_b =
        crate::hydraulics::chamber_pressure_rate(p.beta, vb, q_b + v * p.a_b + q_li - q_leb);
    use crate::hydraulics::floored_rate;
    (
        floored_rate(pa_state, rate_a),
        floored_rate(pb_state, rate_b),
    )
}

/// Net hydraulic force on the piston towards +x: p_A·A_A − p_B·A_B [N].
#[inline]
pub fn hydraulic_force<T: Real>(p: &AxisParams, pa: T, pb: T) -> T {
    pa * p.a_a - pb * p.a_b
}

/// End-stop contact force [N]: a stiff spring with critical damping that only
/// pushes (never pulls) the piston back inside [0, L].
#[inline]
pub fn stop_force<T: Real>(p: &AxisParams, x: T, v: T) -> T {
    let c = p.stop_damping();
    if x.re() < 0.0 {
        (x * (-p.k_stop) - v * c).max_c(0.0)
    } else if x.re() > p.stroke {
        ((x - p.stroke) * (-p.k_stop) - v * c).min_c(0.0)
    } else {
        T::cst(0.0)
    }
}

/// Friction on the table, opposing v [N]: Couette shear of the guide film
/// η·A_film·v/h_film plus the seals' Coulomb/Stribeck term
/// (F_c + F_s·exp(−(v/v_s)²))·tanh(v/v_creep).
#[inline]
pub fn friction_force<T: Real>(p: &AxisParams, v: T) -> T {
    let film = v * p.film_damping();
    if p.f_coulomb == 0.0 && p.f_stribeck == 0.0 {
        return film;
    }
    let s = v / p.v_stribeck;
    film + ((-s * s).exp() * p.f_stribeck + p.f_coulomb) * (v / p.v_creep).tanh()
}

/// Newton's law for the moving mass:
/// M·ẍ = p_A·A_A − p_B·A_B − F_friction − F_cut + F_stop.
#[inline]
pub fn acceleration<T: Real>(p: &AxisParams, x: T, v: T, pa: T, pb: T, f_cut: T) -> T {
    (hydraulic_force(p, pa, pb) - friction_force(p, v) - f_cut + stop_force(p, x, v)) / p.mass
}

/// Hydraulic spring stiffness at x with the valve blocked:
/// k_h = β·(A_A²/V_A + A_B²/V_B) [N/m] (= 4βA²/V_t at mid-stroke, symmetric).
pub fn hydraulic_stiffness(p: &AxisParams, x: f64) -> f64 {
    let (va, vb) = volumes(p, x);
    p.beta * (p.a_a * p.a_a / va + p.a_b * p.a_b / vb)
}

/// Undamped hydraulic natural frequency ω_h = √(k_h/M) [rad/s].
pub fn natural_frequency(p: &AxisParams, x: f64) -> f64 {
    (hydraulic_stiffness(p, x) / p.mass).sqrt()
}

/// Damping ratio of the hydraulic mode at x (valve blocked, v = 0): from the
/// eigenvalues of the linearised (v, p_A, p_B) system, which holds the film
/// friction and both leakages. For the symmetric cylinder at mid-stroke this
/// is ζ_h = (C_i + C_e/2)/A·√(βM/V_t) + b/(4A)·√(V_t/(βM)). Returns 1 for a
/// mode without oscillation and NaN if the eigenvalues cannot be found.
pub fn damping_ratio(p: &AxisParams, x: f64) -> f64 {
    let (va, vb) = volumes(p, x);
    let (ka, kb) = (p.beta / va, p.beta / vb);
    let b = p.film_damping() + p.f_coulomb / p.v_creep + p.f_stribeck / p.v_creep;
    let m = nalgebra::Matrix3::new(
        -b / p.mass,
        p.a_a / p.mass,
        -p.a_b / p.mass,
        -ka * p.a_a,
        -ka * (p.c_i + p.c_e),
        ka * p.c_i,
        kb * p.a_b,
        kb * p.c_i,
        -kb * (p.c_i + p.c_e),
    );
    let Some(schur) = nalgebra::linalg::Schur::try_new(m, 1e-14, 10_000) else {
        return f64::NAN;
    };
    schur
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| -l.re / l.norm())
        .next()
        .unwrap_or(1.0)
}
