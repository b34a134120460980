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

/// Field-name suffixes and the unit each names, as the RON files and `--set` keys spell them.
const FIELD_UNITS: &[(&str, &str)] = &[
    ("_lb_in_s_per_deg", "lb in s/deg"),
    ("_n_m_s_per_rad", "N m s/rad"),
    ("_lb_in_per_deg", "lb in/deg"),
    ("_n_m_per_rad", "N m/rad"),
    ("_lb_in_s2", "lb in s^2"),
    ("_kg_m2", "kg m^2"),
    ("_lb_per_in", "lb/in"),
    ("_N_per_m", "N/m"),
    ("_n_per_m", "N/m"),
    ("_lb_in", "lb in"),
    ("_n_m", "N m"),
    ("_deg_s", "deg/s"),
    ("_rad_s", "rad/s"),
    ("_deg", "deg"),
    ("_rad", "rad"),
    ("_lb", "lb"),
    ("_kg", "kg"),
    ("_in", "in"),
    ("_mm", "mm"),
    ("_m", "m"),
    ("_s", "s"),
    ("_g", "g"),
    ("_n", "N"),
    ("_N", "N"),
];

/// The unit a field's name ends in (`k1_lb_per_in` -> `lb/in`, `segments[0].weight_lb` -> `lb`), or
/// `""` for a pure number.
pub fn unit_of_field(field: &str) -> &'static str {
    let name = field.rsplit('.').next().unwrap_or(field);
    FIELD_UNITS.iter().filter(|(s, _)| name.ends_with(s)).max_by_key(|(s, _)| s.len()).map_or("", |(_, u)| u)
}

/// `v` as the user wrote it in `field`, with the field's unit: `-1000 lb/in` for `k1_lb_per_in`.
pub fn as_written(field: &str, v: f64) -> String {
    match unit_of_field(field) {
        "" => readable(v),
        u => format!("{} {u}", readable(v)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_is_quoted_in_the_unit_its_field_names() {
        assert_eq!(as_written("spring.k1_lb_per_in", -1000.0), "-1000 lb/in");
        assert_eq!(as_written("segments[0].weight_lb", 1e300), "1e300 lb");
        assert_eq!(as_written("joints[2].coulomb_lb_in", -1.0), "-1 lb in");
        assert_eq!(as_written("ellipsoid.semi_axes_in", 2.0), "2 in");
        assert_eq!(as_written("k_N_per_m", 5.0), "5 N/m");
        assert_eq!(as_written("damping_ratio", 0.2), "0.2");
    }
}
