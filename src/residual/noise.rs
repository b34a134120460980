//! Noise model of a reduced C.G. displacement and GLS whitening.
//!
//! The displacement comes from double integration of (occupant - seat) acceleration, and the model is
//! driven by the *measured* seat acceleration, so both channels' noise enters the residual
//! `r = model - data` through different kernels (white accelerometer noise of variance `s^2` per sample
//! at interval `h` has intensity `q = s^2 h`):
//!
//! * occupant channel: `r = -int int n_o`, impulse kernel `k_o(tau) = -tau`;
//! * seat channel: `r = -H n_s + int int n_s`, kernel `k_s(tau) = tau - x_imp(tau)`, `x_imp` the impulse
//!   response of the (linearised, first-phase) oscillator; near resonance this *amplifies* seat noise,
//!   which an iid or a plain double-integral model misses;
//! * pre-trigger mean removal leaves each channel with a constant error of variance `s^2/n_pre`:
//!   rank-one terms `t^2/2` (occupant) and `t^2/2 - x_step(t)` (seat);
//! * a white floor `sigma_disp` (digitizing of a displacement record; for accelerometer data a tiny
//!   numerical floor).
//!
//! `Sigma = q_o K_o K_o^T + q_s K_s K_s^T + (s_o^2/n_pre) c_o c_o^T + (s_s^2/n_pre) c_s c_s^T + sigma_disp^2 I`
//! on a sub-grid of the samples (every `step`-th sample after t = 0; the noise and the signals are
//! smooth, so a grid of ~200 points per test keeps the information and makes the dense Cholesky cheap).
//! The kernel products are computed by midpoint quadrature at half the grid spacing. Whitening is
//! `e = L^-1 r` with `Sigma = L L^T`; the leading `m` rows of `L` whiten the first `m` grid points
//! alone (used for the held-out early/late split).

use nalgebra::DMatrix;
use serde::Serialize;

use crate::lumped::exact::Oscillator;
use crate::lumped::model::LumpedModel;
use crate::lumped::model::Phases;
use crate::{Error, Result};

/// How the model propagates seat-channel noise (the `H` of `int int n_s - H n_s`): the baseline
/// oscillator's first (pre-bottoming) phase, time-invariant, unless a trajectory is given.
#[derive(Debug, Clone)]
pub struct SeatResponse {
    /// The baseline oscillator's first phase: the response when `trajectory` is `None`.
    pub first_phase: Oscillator,
    /// The declared model linearised along its trajectory, when given.
    pub trajectory: Option<Trajectory>,
}

/// The declared model linearised along its trajectory: the phase (k1 or k2, and its damping) at
/// each time from the compression `x = -cg_disp` of the model response on the full-rate times
/// `t`, with the velocity jump `-(c_new - c_old) dx` of a damping step at `Dbot` when the phase
/// switches (the tangent of a trajectory crossing a discontinuous damping force).
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// The declared model (its phases).
    pub model: LumpedModel,
    /// Full-rate times \[s\].
    pub t: Vec<f64>,
    /// Model compression at `t` \[m\].
    pub x: Vec<f64>,
}

impl SeatResponse {
    /// Unit-velocity impulse response `g(t_j, u_l)`, `u_l = (l + 1/2) du`, as an `m x nq` matrix
    /// (zero for `u_l >= t_j`).
    fn impulse(&self, tg: &[f64], du: f64, nq: usize, off: f64) -> DMatrix<f64> {
        let m = tg.len();
        let mut g = DMatrix::zeros(m, nq);
        match &self.trajectory {
            None => {
                let osc = &self.first_phase;
                for j in 0..m {
                    for l in 0..nq {
                        let u = (l as f64 + off) * du;
                        if u >= tg[j] {
                            break;
                        }
                        g[(j, l)] = osc.transition(tg[j] - u).e[0][1];
                    }
                }
            }
            Some(Trajectory { model, t, x }) => {
                let ph = Phases::of(model);
                let p2 = ph.p2.map(|(o, _)| o).unwrap_or(ph.p1);
                let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
                let x_at = |s: f64| {
                    let f = ((s - t[0]) / dt).clamp(0.0, (t.len() - 1) as f64);
                    let i = (f.floor() as usize).min(t.len() - 2);
                    x[i] + (f - i as f64) * (x[i + 1] - x[i])
                };
                // phase of lattice interval [i du, (i+1) du] (0: first, 1: bottomed)
                let phase: Vec<usize> =
                    (0..nq).map(|i| usize::from(x_at((i as f64 + 0.5) * du) > ph.dbot)).collect();
                let osc = [ph.p1, p2];
                let full = [osc[0].transition(du), osc[1].transition(du)];
                let half = [osc[0].transition(du / 2.0), osc[1].transition(du / 2.0)];
                // grid time t_j sits on lattice boundary b_j = t_j / du
                let b: Vec<usize> = tg.iter().map(|&tj| (tj / du).round() as usize).collect();
                let step = |e: &[[f64; 2]; 2], s: (f64, f64)| {
                    (e[0][0] * s.0 + e[0][1] * s.1, e[1][0] * s.0 + e[1][1] * s.1)
                };
                for l in 0..nq {
                    // start at u_l with unit velocity, to the boundary l + 1
                    let mut s =
                        step(if off > 0.0 { &half[phase[l]].e } else { &full[phase[l]].e }, (0.0, 1.0));
                    let mut j = b.partition_point(|&bj| bj <= l);
                    for i in (l + 1)..=nq {
                        while j < m && b[j] == i {
                            g[(j, l)] = s.0;
                            j += 1;
                        }
                        if i >= nq || j >= m {
                            break;
                        }
                        if phase[i] != phase[i - 1] {
                            s.1 -= (osc[phase[i]].c - osc[phase[i - 1]].c) * s.0;
                        }
                        s = step(&full[phase[i]].e, s);
                    }
                }
            }
        }
        g
    }
}

/// Noise parameters of one test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NoiseParams {
    /// Occupant-channel white noise, standard deviation per sample [m/s^2].
    pub sigma_occ_mps2: f64,
    /// Seat-channel white noise, standard deviation per sample [m/s^2].
    pub sigma_seat_mps2: f64,
    /// Sample interval of the accelerometer record \[s\].
    pub dt_s: f64,
    /// Number of pre-trigger samples whose mean was removed (0: no mean removal term).
    pub n_pretrigger: usize,
    /// White displacement floor \[m\].
    pub sigma_disp_m: f64,
    /// Where the values come from: `pretrigger` (the window's sample variance), `assumed`
    /// (`--sigma-accel`) or `record_high_frequency` (third differences of each channel of the record,
    /// [`high_frequency_noise`]).
    pub source: &'static str,
    /// Quantisation steps detected in the record, `[occupant channel or cg_disp, seat channel]` (SI;
    /// 0 when none was detected). Present only when the noise was estimated from the record.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quantisation_step: Option<[f64; 2]>,
    /// Include the reduction's sampling error at the damping steps ([`Whitener::build`]); set for
    /// raw pairs without a pre-trigger window (kept off on the pre-trigger path, whose bench numbers
    /// were measured without it).
    #[serde(skip)]
    pub sampling_kicks: bool,
}

/// Quantisation step of a sampled channel: the smallest nonzero step between consecutive samples,
/// accepted when at least 99 % of the samples lie within 1 % of a step on the lattice through the
/// first sample (0: no quantisation detected).
pub fn quantisation_step(x: &[f64]) -> f64 {
    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tiny = 1e-9 * scale.max(1e-300);
    let q = x.windows(2).map(|w| (w[1] - w[0]).abs()).filter(|&d| d > tiny).fold(f64::INFINITY, f64::min);
    if !q.is_finite() {
        return 0.0;
    }
    let on = x
        .iter()
        .filter(|&&v| {
            let k = (v - x[0]) / q;
            (k - k.round()).abs() < 0.01
        })
        .count();
    if on as f64 >= 0.99 * x.len() as f64 {
        q
    } else {
        0.0
    }
}

/// White-noise standard deviation per sample of a channel from its high-frequency part, and its
/// quantisation step ([`quantisation_step`]). The third difference `x[i+3] - 3 x[i+2] + 3 x[i+1] -
/// x[i]` of white noise has variance `20 s^2`, while a smooth signal leaves `dt^3` times its third
/// derivative (negligible for a seat pulse or a cushion response above ~1 kHz). Robust to the few
/// spikes a kink leaves: the mean square over the differences within 4.5 robust scales (1.4826 MAD)
/// of zero (a Gaussian loses 7e-5 of its variance there). Quantisation: a rounded channel carries
/// `step^2/12` more variance, which the estimate contains; when the white noise is below the step the
/// estimate is floored at `step / sqrt(12)`.
pub fn high_frequency_noise(x: &[f64]) -> (f64, f64) {
    let d3: Vec<f64> = x.windows(4).map(|w| w[3] - 3.0 * w[2] + 3.0 * w[1] - w[0]).collect();
    let step = quantisation_step(x);
    if d3.is_empty() {
        return (step / 12f64.sqrt(), step);
    }
    let mut a: Vec<f64> = d3.iter().map(|v| v.abs()).collect();
    a.sort_by(|p, q| p.partial_cmp(q).unwrap_or(std::cmp::Ordering::Equal));
    let cut = 4.5 * 1.4826 * a[a.len() / 2];
    let (ss, n) = d3.iter().filter(|v| v.abs() <= cut).fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
    let s = if n > 0 { (ss / n as f64 / 20.0).sqrt() } else { 0.0 };
    (s.max(step / 12f64.sqrt()), step)
}

impl NoiseParams {
    /// Estimate from the pre-trigger window (t < 0) of the raw pair: sample standard deviation of each
    /// channel (quantisation included). `src` names the file in errors.
    pub fn from_pretrigger(src: &str, time_s: &[f64], seat: &[f64], occ: &[f64]) -> Result<NoiseParams> {
        let n = time_s.partition_point(|&t| t < 0.0);
        if n < 20 {
            return Err(Error::input(
                src,
                format!(
                    "the noise model needs a pre-trigger window (t < 0) of at least 20 samples, found {n}"
                ),
            ));
        }
        let sd = |x: &[f64]| {
            let m = x.iter().sum::<f64>() / x.len() as f64;
            (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (x.len() - 1) as f64).sqrt()
        };
        let dt = (time_s[time_s.len() - 1] - time_s[0]) / (time_s.len() - 1) as f64;
        let so = sd(&occ[..n]);
        let ss = sd(&seat[..n]);
        if !(so > 0.0 && ss > 0.0) {
            return Err(Error::input(src, "pre-trigger window has zero variance on a channel: the noise model cannot be estimated (add --sigma-accel)"));
        }
        // sigma_disp is a numerical floor only: an accelerometer reduction has no white displacement
        // error (a 0.1 um floor over-predicted the 10 kHz noise by 40 %, validation/loop/README.md).
        Ok(NoiseParams {
            sigma_occ_mps2: so,
            sigma_seat_mps2: ss,
            dt_s: dt,
            n_pretrigger: n,
            sigma_disp_m: 1e-9,
            source: "pretrigger",
            quantisation_step: None,
            sampling_kicks: false,
        })
    }

    /// Estimate from a record without a pre-trigger window ([`high_frequency_noise`] of each channel,
    /// full rate). Raw pair (`occ` the occupant channel): white noise of both channels, quantisation
    /// included, no mean-removal term, and the 1 nm numerical floor. Digitized curve (`disp` the
    /// `cg_disp` record): the digitizing noise is the white displacement floor, the seat channel's noise
    /// is estimated the same way, the occupant channel has none. `src` names the file in errors.
    pub fn from_record(
        src: &str,
        time_s: &[f64],
        seat: &[f64],
        occ: Option<&[f64]>,
        disp: Option<&[f64]>,
    ) -> Result<NoiseParams> {
        let n = time_s.len();
        if n < 20 {
            return Err(Error::input(
                src,
                format!("need at least 20 samples to estimate the noise, got {n}"),
            ));
        }
        let dt = (time_s[n - 1] - time_s[0]) / (n - 1) as f64;
        let (ss, qs) = high_frequency_noise(seat);
        let (so, qo, sd) = match (occ, disp) {
            (Some(o), _) => {
                let (so, qo) = high_frequency_noise(o);
                (so, qo, 1e-9)
            }
            (None, Some(d)) => {
                let (sd, qd) = high_frequency_noise(d);
                (0.0, qd, sd.max(1e-9))
            }
            (None, None) => return Err(Error::input(src, "needs occupant_accel or cg_disp")),
        };
        if occ.is_some() && !(so > 0.0 && ss > 0.0) {
            return Err(Error::input(src, "a channel has no high-frequency content (noise-free or constant record): the noise model cannot be estimated from the record (add --sigma-accel)"));
        }
        Ok(NoiseParams {
            sigma_occ_mps2: so,
            sigma_seat_mps2: ss,
            dt_s: dt,
            n_pretrigger: 0,
            sigma_disp_m: sd,
            source: "record_high_frequency",
            quantisation_step: Some([qo, qs]),
            sampling_kicks: occ.is_some(),
        })
    }
}

/// The reduction's sampling error at the bilinear damping steps, as rank-one noise terms `(t_c,
/// var)`: where the trajectory crosses `Dbot` (time `t_c`, velocity `v`), the relative acceleration
/// jumps by `(c2 - c1) v`, and the trapezoid integration over the sample interval holding the jump
/// misses `dt (c2 - c1) v (1/2 - theta)` of velocity, `theta` the jump's place in the interval
/// (uniform over crossings: variance `(dt (c2 - c1) v)^2 / 12`); the displacement error is that
/// velocity times `(t - t_c)+`. The model (exact solver) has no such error, so it enters the residual.
/// Only the trajectory kernel knows the crossings.
fn sampling_kicks(seat: &SeatResponse, dt: f64) -> Vec<(f64, f64)> {
    let Some(Trajectory { model, t, x }) = &seat.trajectory else { return vec![] };
    let ph = Phases::of(model);
    let Some((o2, _)) = ph.p2 else { return vec![] };
    let dc = o2.c - ph.p1.c;
    (1..x.len())
        .filter(|&i| (x[i] > ph.dbot) != (x[i - 1] > ph.dbot))
        .map(|i| {
            let h = t[i] - t[i - 1];
            let v = (x[i] - x[i - 1]) / h;
            let tc = t[i - 1] + (ph.dbot - x[i - 1]) / (x[i] - x[i - 1]) * h;
            (tc, (dt * dc * v).powi(2) / 12.0)
        })
        .collect()
}

/// The whitening operator of one test on its grid.
#[derive(Debug, Clone)]
pub struct Whitener {
    /// Cholesky factor (lower) of the grid covariance, row-major, `m x m`.
    rows: Vec<f64>,
    m: usize,
}

impl Whitener {
    /// Build for grid times `tg` (all > 0, increasing, uniform spacing) with the seat-noise response
    /// `seat`: the baseline oscillator's first phase (time-invariant) or the piecewise response
    /// linearised along the model's trajectory.
    pub fn build(np: &NoiseParams, tg: &[f64], seat: &SeatResponse, discrete: bool) -> Result<Whitener> {
        let m = tg.len();
        let dg = if m > 1 { tg[1] - tg[0] } else { tg[0] };
        let tmax = tg[m - 1];
        // lattice: midpoints at half the grid spacing (quadrature of the continuous kernels), or the
        // samples themselves with the exact weights of the double trapezoid integration (`discrete`)
        let (du, off) = if discrete { (np.dt_s, 0.0) } else { (dg / 2.0, 0.5) };
        let nq = if discrete { (tmax / du).round() as usize } else { (tmax / du).ceil() as usize };
        let g = seat.impulse(tg, du, nq, off);
        let mut go = DMatrix::zeros(m, nq);
        let mut gs = DMatrix::zeros(m, nq);
        let sq = du.sqrt();
        // kernels on the lattice tau = t_j - u_l
        for j in 0..m {
            for l in 0..nq {
                let u = (l as f64 + off) * du;
                if discrete {
                    // unit sample at u_l through two trapezoid integrations from t = 0, evaluated at
                    // t_j (l = 0 carries half weight); the model sees a hat of area dt (dt/2 at 0)
                    let i = (tg[j] / du).round() as usize;
                    if l > i {
                        break;
                    }
                    let w = if l == 0 {
                        (2 * i) as f64 - 1.0
                    } else if l == i {
                        0.25
                    } else {
                        (i - l) as f64
                    } * du
                        * du;
                    let w = if l == 0 { w / 4.0 * 1.0 } else { w };
                    let area = if l == 0 { du / 2.0 } else { du };
                    go[(j, l)] = -w / sq;
                    gs[(j, l)] = (w - g[(j, l)] * area) / sq;
                    continue;
                }
                if u >= tg[j] {
                    break;
                }
                let tau = tg[j] - u;
                go[(j, l)] = -tau * sq;
                gs[(j, l)] = (tau - g[(j, l)]) * sq;
            }
        }
        let qo = np.sigma_occ_mps2.powi(2) * np.dt_s;
        let qs = np.sigma_seat_mps2.powi(2) * np.dt_s;
        let mut cov = &go * go.transpose() * qo + &gs * gs.transpose() * qs;
        if np.n_pretrigger > 0 {
            let n = np.n_pretrigger as f64;
            let co: Vec<f64> = tg.iter().map(|t| t * t / 2.0).collect();
            let cs: Vec<f64> = match &seat.trajectory {
                None => {
                    let osc = &seat.first_phase;
                    tg.iter().map(|&t| t * t / 2.0 - (1.0 - osc.transition(t).e[0][0]) / osc.w2).collect()
                }
                // step response = quadrature of the impulse response over the lattice
                Some(_) => (0..m).map(|j| gs.row(j).sum() * sq).collect(),
            };
            let (vo, vs) = (np.sigma_occ_mps2.powi(2) / n, np.sigma_seat_mps2.powi(2) / n);
            for j in 0..m {
                for k in 0..m {
                    cov[(j, k)] += vo * co[j] * co[k] + vs * cs[j] * cs[k];
                }
            }
        }
        if np.sampling_kicks {
            for (tc, var) in sampling_kicks(seat, np.dt_s) {
                let col: Vec<f64> = tg.iter().map(|&t| (t - tc).max(0.0)).collect();
                for j in 0..m {
                    for k in 0..m {
                        cov[(j, k)] += var * col[j] * col[k];
                    }
                }
            }
        }
        for j in 0..m {
            cov[(j, j)] += np.sigma_disp_m.powi(2);
        }
        let ch = cov
            .cholesky()
            .ok_or_else(|| Error::Numerical("noise covariance is not positive definite".into()))?;
        let l = ch.l();
        let mut rows = vec![0.0; m * m];
        for i in 0..m {
            for k in 0..=i {
                rows[i * m + k] = l[(i, k)];
            }
        }
        Ok(Whitener { rows, m })
    }

    /// Mean of the covariance's diagonal [m^2]: the expected mean square of the noise alone in the
    /// test's displacement over the grid (what no model's error against the data can go below).
    pub fn mean_variance(&self) -> f64 {
        let m = self.m;
        (0..m).map(|i| self.rows[i * m..i * m + i + 1].iter().map(|x| x * x).sum::<f64>()).sum::<f64>()
            / m.max(1) as f64
    }

    /// Grid size.
    pub fn len(&self) -> usize {
        self.m
    }

    /// True when the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.m == 0
    }

    /// Whiten the first `m` entries of `r` into `out[..m]` (forward substitution with the leading block).
    pub fn whiten(&self, r: &[f64], m: usize, out: &mut [f64]) {
        for i in 0..m {
            let row = &self.rows[i * self.m..i * self.m + i + 1];
            let s: f64 = row[..i].iter().zip(&out[..i]).map(|(a, b)| a * b).sum();
            out[i] = (r[i] - s) / row[i];
        }
    }
}
