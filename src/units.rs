//! Unit constants. Everything inside egress is SI (m, kg, s, N, rad); these convert at the edges.

/// Standard gravity [m/s^2] (exact, CGPM 1901). Also the factor for accelerations given in g.
pub const G: f64 = 9.80665;
/// One inch \[m\] (exact).
pub const INCH: f64 = 0.0254;
/// One foot \[m\] (exact).
pub const FOOT: f64 = 0.3048;
/// One pound-mass \[kg\] (exact, international avoirdupois pound).
pub const LB_MASS: f64 = 0.45359237;
/// One pound-force \[N\] (= 1 lb x standard gravity, exact).
pub const LBF: f64 = LB_MASS * G;
/// One lbf/in [N/m].
pub const LBF_PER_IN: f64 = LBF / INCH;
/// One lbf*s/in [N*s/m].
pub const LBF_S_PER_IN: f64 = LBF / INCH;
/// One lbf*in \[N*m\].
pub const LBF_IN: f64 = LBF * INCH;
/// One lbm*in^2 [kg*m^2].
pub const LB_IN2: f64 = LB_MASS * INCH * INCH;
/// One degree \[rad\].
pub const DEG: f64 = std::f64::consts::PI / 180.0;

/// Mass \[kg\] of an occupant of weight `w_lb` \[lbf\] (weight measured under standard gravity).
pub fn mass_from_weight_lb(w_lb: f64) -> f64 {
    w_lb * LB_MASS
}

/// `v` as a message shows it: plain between 1e-4 and 1e9 in magnitude (and 0), scientific outside,
/// so that an absurd input such as `1e300` is quoted as written rather than as 301 digits.
pub fn readable(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}
