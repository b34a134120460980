//! Windblast on contact ellipsoids, as ATB V.3 computes it (cards E.6 and F.7; routines WINDY,
//! WIND_GRID and WIND_AREA, read in the ATB source and re-derived here).
//!
//! All vectors are in one common frame ("world": egress passes the engine frame), except
//! where a name says `_ground` (the ground's axes, in which ATB forms the pressure components).
//!
//! **Pressure.** The load per unit projected area is a vector `p` \[Pa\]:
//! * velocity law (E.6 with a specific-heat ratio): each ground-axes component of the velocity `V`
//!   of a named segment relative to still air gives `p_i = -sign(V_i) Cd rho V_i^2 / 2`, with
//!   `rho = gamma p_abs / c^2`. Per component, as ATB: `p` is not parallel to `-V` unless `V` lies on
//!   an axis, and `|p| <= rho |V|^2 / 2`;
//! * table law: `p(t)` tabulated in the ground's axes, linear between rows, held at the end rows.
//!
//! **Exposure.** Only the part of the ellipsoid on the exposed side of the allocation's wind plane
//! (`n . (x - x0) <= 0`, the side opposite the plane's normal) is loaded.
//!
//! **Grid method** ([`grid_load`], ATB's WIND_GRID, the one the ACES II deck uses). The ellipsoid's
//! silhouette along the wind direction `e3 = p / |p|` is an ellipse with semi-axis vectors `u1`,
//! `u2`. Rays along `e3` through the points `0.999 (i u1 + j u2) / 10`, `i, j = -10..10`, each stand
//! for a cell of area `|u1| |u2| / 100`; a ray that misses the ellipsoid is dropped (317 rays hit:
//! the grid area of a whole silhouette is `3.17 |u1| |u2|`, 0.9 % above the ellipse's `pi |u1| |u2|`).
//! A cell counts when its windward surface point is exposed and no blocking ellipsoid's entry point
//! on the same ray lies upstream of it. Each cell carries `p dA` at its windward point: the force is
//! `N dA p` and the moment about the C.G. `sum (x_k - c_g) x (p dA)`.
//!
//! **Entire-area method** ([`area_load`], ATB's WIND_AREA): the ellipsoid's full shadow area along
//! `e3`, `A = pi a b c sqrt(e3^T M e3)` (`M` the ellipsoid's quadratic form), times `1 - s^2` with
//! `s = (b - d) / (b + h)` clamped to `[0, 1)` (`d` the centre's distance on the exposed side, `h` the
//! half-width along the plane normal, `b` the half-extent along the normal of the shadow boundary);
//! applied at `centre - s M^-1 n / h`. ATB's rule: exact when the wind is along the plane normal and a
//! principal axis (then `b = 0` and `1 - s^2` is the exact section), a smooth interpolation otherwise.

use nalgebra::{Matrix2, Vector3};

use crate::forces::ellipsoid::{tangent_basis, ContactPlane, PosedEllipsoid};

/// Grid steps from the silhouette centre to its edge (ATB's WIND_GRID uses 10).
pub const GRID_STEPS: i32 = 10;
/// Shrink factor of the grid points so that edge rays hit (ATB: 0.999).
pub const GRID_SHRINK: f64 = 0.999;

/// Per-component dynamic pressure of ATB's velocity law \[Pa\], ground axes: `-sign(V_i) Cd rho V_i^2 / 2`
/// for the velocity `v_ground` [m/s, ground axes] of the wind's velocity segment relative to still
/// air, density `rho` [kg/m^3] and drag coefficient `cd` [-].
pub fn velocity_pressure_ground(v_ground: &Vector3<f64>, rho: f64, cd: f64) -> Vector3<f64> {
    v_ground.map(|v| -0.5 * cd * rho * v * v.abs())
}

/// The wind load on one ellipsoid: force and moment, world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WindLoad {
    /// Total wind force \[N\], world frame.
    pub force: Vector3<f64>,
    /// Moment of the wind force about the body's C.G. [N m], world frame.
    pub moment: Vector3<f64>,
    /// Loaded projected area [m^2].
    pub area: f64,
}

/// Whether no part of `e` lies on the exposed side of `plane` (ATB's gate before either method).
pub fn wholly_sheltered(e: &PosedEllipsoid, plane: &ContactPlane) -> bool {
    let n = plane.normal.into_inner();
    plane.height(&e.centre) - e.extent(&n) > 0.0
}

/// Whether all of `e` lies on the exposed side of `plane` (the grid method then tests no cell
/// against the plane).
pub fn wholly_exposed(e: &PosedEllipsoid, plane: &ContactPlane) -> bool {
    let n = plane.normal.into_inner();
    plane.height(&e.centre) + e.extent(&n) <= 0.0
}

/// A ray-ellipsoid test prepared for rays `q + s e3` with `q = c0 + a u1 + b u2` (grid coordinates
/// `a`, `b` from the silhouette centre `c0`): the quadratic `A s^2 + 2 B s + C = 0` of the
/// ellipsoid in the ray parameter, with `B` and `C` polynomial in `(a, b)`.
#[derive(Debug, Clone, Copy)]
struct RayQuadric {
    a: f64,
    b0: f64,
    b_u: [f64; 2],
    c0: f64,
    c_u: [f64; 2],
    c_uu: [f64; 3],
    /// `by^2 - A cyy` ([`Self::row`]'s quadratic coefficient, the same for every row).
    alpha: f64,
    /// `A - by^2 / cyy` ([`Self::front_range`]'s quadratic coefficient, the same for every row).
    front_a: f64,
}

impl RayQuadric {
    fn new(e: &PosedEllipsoid, c0: &Vector3<f64>, u: &[Vector3<f64>; 2], e3: &Vector3<f64>) -> Self {
        let m = e.form();
        let w0 = c0 - e.centre;
        let (me3, mw0) = (m * e3, m * w0);
        let (mu0, mu1) = (m * u[0], m * u[1]);
        let (a, by, cyy) = (e3.dot(&me3), u[1].dot(&me3), u[1].dot(&mu1));
        Self {
            a,
            b0: w0.dot(&me3),
            b_u: [u[0].dot(&me3), by],
            c0: w0.dot(&mw0) - 1.0,
            c_u: [2.0 * u[0].dot(&mw0), 2.0 * u[1].dot(&mw0)],
            c_uu: [u[0].dot(&mu0), 2.0 * u[0].dot(&mu1), cyy],
            alpha: by * by - a * cyy,
            front_a: a - by * by / cyy,
        }
    }

    /// The interval of grid coordinate `y` whose rays hit, on the grid row `x` (`None`: the row
    /// misses). The discriminant of the ray quadratic is a quadratic in `y`, negative far out.
    fn row(&self, x: f64) -> Option<(f64, f64)> {
        let bx = self.b0 + self.b_u[0] * x;
        let cx = self.c0 + self.c_u[0] * x + self.c_uu[0] * x * x;
        let (by, alpha) = (self.b_u[1], self.alpha);
        let beta = 2.0 * bx * by - self.a * (self.c_u[1] + self.c_uu[1] * x);
        let gamma = bx * bx - self.a * cx;
        let d = beta * beta - 4.0 * alpha * gamma;
        if !(alpha < 0.0) || d < 0.0 {
            return None;
        }
        let (r1, r2) = ((-beta + d.sqrt()) / (2.0 * alpha), (-beta - d.sqrt()) / (2.0 * alpha));
        Some((r1.min(r2), r1.max(r2)))
    }

    /// The grid coordinates `x` of the rows [`Self::row`] can find hits on: where its discriminant,
    /// a quadratic in `x`, is not negative (`None`: no row). Widened by `ROW_MARGIN` so that round-off
    /// never drops a row; rows inside it are decided by [`Self::row`] itself.
    fn rows(&self) -> Option<(f64, f64)> {
        // the discriminant d(x) = p0 + p1 x + p2 x^2, from its definition in `row`
        let (by, alpha) = (self.b_u[1], self.alpha);
        let (beta0, beta1) =
            (2.0 * self.b0 * by - self.a * self.c_u[1], 2.0 * self.b_u[0] * by - self.a * self.c_uu[1]);
        let (g0, g1, g2) = (
            self.b0 * self.b0 - self.a * self.c0,
            2.0 * self.b0 * self.b_u[0] - self.a * self.c_u[0],
            self.b_u[0] * self.b_u[0] - self.a * self.c_uu[0],
        );
        let (p0, p1, p2) = (
            beta0 * beta0 - 4.0 * alpha * g0,
            2.0 * beta0 * beta1 - 4.0 * alpha * g1,
            beta1 * beta1 - 4.0 * alpha * g2,
        );
        if !(alpha < 0.0) || !(p2 < 0.0) {
            // not an ellipsoid's bounded silhouette (never for a valid ellipsoid): every row
            return Some((f64::NEG_INFINITY, f64::INFINITY));
        }
        let disc = p1 * p1 - 4.0 * p2 * p0;
        if disc < 0.0 {
            return None;
        }
        let (r1, r2) = ((-p1 + disc.sqrt()) / (2.0 * p2), (-p1 - disc.sqrt()) / (2.0 * p2));
        let margin = ROW_MARGIN * (1.0 + r1.abs().max(r2.abs()));
        Some((r1.min(r2) - margin, r1.max(r2) + margin))
    }

    /// The range `(nearest, farthest)` of the entry parameter over the rays of grid row `x` that hit,
    /// `(lo, hi)` their `y` interval ([`Self::row`]). The row's plane cuts the ellipsoid in an ellipse
    /// in `(y, s)`; the windward half's nearest point is that ellipse's lowest `s` (where the
    /// quadratic's `y` derivative vanishes), its farthest lies on the silhouette, at an end of the
    /// interval (where the ray grazes, `s = -B / A`).
    fn front_range(&self, x: f64, (lo, hi): (f64, f64)) -> (f64, f64) {
        let bx = self.b0 + self.b_u[0] * x;
        let cx = self.c0 + self.c_u[0] * x + self.c_uu[0] * x * x;
        let (by, cy, cyy) = (self.b_u[1], self.c_u[1] + self.c_uu[1] * x, self.c_uu[2]);
        // A - by^2 / cyy > 0 (Cauchy-Schwarz in the ellipsoid's positive definite form)
        let (qa, qb, qc) = (self.front_a, 2.0 * bx - cy * by / cyy, cx - cy * cy / (4.0 * cyy));
        let nearest = (-qb - (qb * qb - 4.0 * qa * qc).max(0.0).sqrt()) / (2.0 * qa);
        // max(-u / A, -v / A) = max(-u, -v) / A: A > 0 and rounding is monotone (one division)
        let farthest = (-(bx + by * lo)).max(-(bx + by * hi)) / self.a;
        (nearest, farthest)
    }

    /// Entry parameters `s` of the rays of grid row `x` at the coordinates `ys`, into `out` (same
    /// length): NaN where a ray misses. One pass, written so that it vectorises.
    #[inline]
    fn row_entries(&self, x: f64, ys: &[f64], out: &mut [f64]) {
        let bx = self.b0 + self.b_u[0] * x;
        let cx = self.c0 + self.c_u[0] * x + self.c_uu[0] * x * x;
        let cy = self.c_u[1] + self.c_uu[1] * x;
        for (s, &y) in out.iter_mut().zip(ys) {
            let b = bx + self.b_u[1] * y;
            let c = cx + (cy + self.c_uu[2] * y) * y;
            *s = (-b - (b * b - self.a * c).sqrt()) / self.a;
        }
    }
}

/// The silhouette of `e` along the unit direction `e3`: semi-axis vectors (world frame, perpendicular
/// to `e3`) of the ellipse the ellipsoid's shadow fills on a plane normal to `e3`.
fn silhouette(e: &PosedEllipsoid, e3: &Vector3<f64>) -> [Vector3<f64>; 2] {
    let (t1, t2) = tangent_basis(e3);
    let m = e.form();
    let (mt1, mt2, me3) = (m * t1, m * t2, m * e3);
    let m33 = e3.dot(&me3);
    let (m13, m23) = (t1.dot(&me3), t2.dot(&me3));
    // Schur complement: the quadratic form of the projection along e3
    let s = Matrix2::new(
        t1.dot(&mt1) - m13 * m13 / m33,
        t1.dot(&mt2) - m13 * m23 / m33,
        t2.dot(&mt1) - m23 * m13 / m33,
        t2.dot(&mt2) - m23 * m23 / m33,
    );
    let eig = s.symmetric_eigen();
    let axis = |k: usize| {
        let v = eig.eigenvectors.column(k);
        (t1 * v[0] + t2 * v[1]) / eig.eigenvalues[k].sqrt()
    };
    [axis(0), axis(1)]
}

/// The own ellipsoid's ray entries of [`grid_load`], solved row by row on demand.
struct OwnRows {
    q: RayQuadric,
    /// Entry parameter of each row's rays (valid over `solved`).
    s: [[f64; CELLS_PER_ROW]; CELLS_PER_ROW],
    /// Each row's solved cells `start..end` (empty: none).
    solved: [(usize, usize); CELLS_PER_ROW],
}

impl OwnRows {
    /// Row `row`'s entries, solved at least over cells `k0..=k1` (the solved range grows to the
    /// hull of the requests; a ray that misses by round-off grazes: `s = -B / A`).
    fn solve(&mut self, row: usize, (k0, k1): (usize, usize)) -> &[f64; CELLS_PER_ROW] {
        let (x, ys, q) = (GRID_COORDS[row], &GRID_COORDS, &self.q);
        let (lo, hi) = match self.solved[row] {
            (a, b) if a == b => (k0, k0),
            r => r,
        };
        let out = &mut self.s[row];
        for r in [k0.min(lo)..lo, hi..(k1 + 1).max(hi)] {
            q.row_entries(x, &ys[r.clone()], &mut out[r.clone()]);
            out[r].iter_mut().filter(|s| s.is_nan()).for_each(|s| *s = -q.b0 / q.a);
        }
        self.solved[row] = (k0.min(lo), (k1 + 1).max(hi));
        out
    }
}

/// Relative widening of a blocker's row range ([`RayQuadric::rows`]).
const ROW_MARGIN: f64 = 1e-9;

/// Gap [m] by which a blocker's entries over a grid row must clear the own ellipsoid's for the
/// row to be decided whole (closer: cell by cell).
const FRONT_MARGIN: f64 = 1e-9;

/// Most blockers of one grid allocation (ATB's WIND_GRID work arrays hold 15).
pub const MAX_BLOCKERS: usize = 15;

/// ATB's grid method (see the module documentation): the wind load of pressure `p` [Pa, world frame]
/// on ellipsoid `e` of a body whose C.G. is at `cg`, exposed beyond `plane`, with `blockers` (at most
/// [`MAX_BLOCKERS`]; more are ignored) shading it. Zero when `p` is zero or the ellipsoid is wholly
/// sheltered.
///
/// Cost: the grid is walked a row at a time, each row's cells a bit mask. A ray hits the ellipsoid
/// iff its grid point lies inside the unit circle of the silhouette's semi-axes, and a blocker's
/// rays hit on one interval of each row (both found without solving a ray); a cell's moment arm
/// along the wind does not matter (the cell force is parallel to the wind), so a ray is only solved
/// where it decides something: on a partly exposed ellipsoid, or where a blocker that is not wholly
/// upstream covers the cell.
pub fn grid_load(
    e: &PosedEllipsoid,
    cg: &Vector3<f64>,
    plane: &ContactPlane,
    p: &Vector3<f64>,
    blockers: &[PosedEllipsoid],
) -> WindLoad {
    grid_geometry(e, cg, plane, p, blockers).map_or_else(WindLoad::default, |g| g.load(p))
}

/// What [`grid_load`] finds of the grid, before the pressure's magnitude is applied: the loaded
/// cells, each cell's area and the sum of their moment arms. Depends on the pressure's direction
/// only; [`GridGeometry::load`] applies the pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridGeometry {
    /// Number of loaded cells [-] (a whole number, as a float).
    pub cells: f64,
    /// Projected area of one cell [m^2]: `|u1| |u2| / 100`.
    pub cell_area: f64,
    /// Sum over the loaded cells of the windward point's offset from the body's C.G., without its
    /// component along the wind (which has no moment) \[m\], world frame.
    pub arm: Vector3<f64>,
}

impl GridGeometry {
    /// The load of pressure `p` [Pa, world frame] on these cells: force `N dA p` \[N\], moment
    /// `arm x (p dA)` [N m] about the C.G., world frame; exactly [`grid_load`]'s arithmetic.
    #[inline]
    pub fn load(&self, p: &Vector3<f64>) -> WindLoad {
        self.load_with_arm(p, &self.arm)
    }

    /// [`load`](Self::load) with the cells' summed arm replaced by `arm` [m, world frame] (the arm
    /// carried with the body since the geometry was found).
    #[inline]
    pub fn load_with_arm(&self, p: &Vector3<f64>, arm: &Vector3<f64>) -> WindLoad {
        let f_cell = p * self.cell_area;
        WindLoad { force: f_cell * self.cells, moment: arm.cross(&f_cell), area: self.cell_area * self.cells }
    }
}

/// [`grid_load`]'s grid: `None` where the load is zero whatever the pressure's magnitude (`p` zero or
/// not finite, or the ellipsoid wholly sheltered); arguments as [`grid_load`]'s.
pub fn grid_geometry(
    e: &PosedEllipsoid,
    cg: &Vector3<f64>,
    plane: &ContactPlane,
    p: &Vector3<f64>,
    blockers: &[PosedEllipsoid],
) -> Option<GridGeometry> {
    let pn = p.norm();
    if pn == 0.0 || !pn.is_finite() || wholly_sheltered(e, plane) {
        return None;
    }
    let e3 = p / pn;
    let u = silhouette(e, &e3);
    let c0 = e.centre;
    let own = RayQuadric::new(e, &c0, &u, &e3);
    let reach = e.semi_axes.max();
    let along = c0.dot(&e3);
    // Blockers that can shade: their shadow overlaps ours and they are not wholly downstream; those
    // wholly upstream shade every cell their shadow covers without a depth comparison.
    let mut near = [(own, false, (0.0, 0.0)); MAX_BLOCKERS];
    let mut n_near = 0;
    let depth = e.extent(&e3);
    for b in blockers.iter().take(MAX_BLOCKERS) {
        let (r, bd) = (b.semi_axes.max(), b.extent(&e3));
        let d = b.centre - c0;
        let lateral = (d - e3 * d.dot(&e3)).norm();
        if lateral <= r + reach && b.centre.dot(&e3) - bd <= along + depth {
            let q = RayQuadric::new(b, &c0, &u, &e3);
            if let Some(rows) = q.rows() {
                near[n_near] = (q, b.centre.dot(&e3) + bd < along - depth, rows);
                n_near += 1;
            }
        }
    }
    // upstream blockers first: they clear cells without solving a ray, so fewer cells are left
    // for the depth comparisons (the result does not depend on the order: each blocker's shade
    // is decided cell by cell, independently of the others)
    let near = &mut near[..n_near];
    near.sort_unstable_by_key(|(_, upstream, _)| !*upstream);
    let near = &*near;
    let n = plane.normal.into_inner();
    let all_exposed = wholly_exposed(e, plane);
    // the height above the plane of the windward point c0 + x u1 + y u2 + s e3, term by term
    let (h_c, h_x, h_y, h_s) = (plane.height(&c0), n.dot(&u[0]), n.dot(&u[1]), n.dot(&e3));
    let ys = &GRID_COORDS;
    // each row's cells still loaded; blocker by blocker, row by row (the rows are independent, so
    // their dependent square roots and divisions overlap)
    let mut masks = ROW_MASKS;
    // the own rays' windward entry parameters, per row solved over `solved[row]` once needed
    let mut own =
        OwnRows { q: own, s: [[0.0; CELLS_PER_ROW]; CELLS_PER_ROW], solved: [(0, 0); CELLS_PER_ROW] };
    if !all_exposed {
        for (row, mask) in masks.iter_mut().enumerate() {
            if *mask == 0 {
                continue;
            }
            let s_own = own.solve(row, mask_span(*mask));
            let h_row = h_c + h_x * ys[row];
            *mask &= !compare_mask(|k| h_row + h_y * ys[k] + h_s * s_own[k] > 0.0);
        }
    }
    // the range of the own entries over each row, found once a blocker needs it
    let mut own_front = [None; CELLS_PER_ROW];
    let mut s_blocker = [0.0; CELLS_PER_ROW];
    for (b, upstream, (x_lo, x_hi)) in near {
        for (row, &x) in ys.iter().enumerate() {
            let mask = masks[row];
            if mask == 0 || x < *x_lo || x > *x_hi {
                continue;
            }
            let Some((lo, hi)) = b.row(x) else { continue };
            let Some(covered) = interval_mask(lo, hi) else { continue };
            if mask & covered == 0 {
                continue;
            }
            if *upstream {
                masks[row] &= !covered;
                continue;
            }
            // the whole row's blocker in front of (or behind) the whole row's own surface: no ray to
            // solve. FRONT_MARGIN keeps near ties to the cell-by-cell comparison.
            let (own_near, own_far) = *own_front[row].get_or_insert_with(|| {
                own.q.row(x).map_or((f64::NAN, f64::NAN), |r| own.q.front_range(x, r))
            });
            let (b_near, b_far) = b.front_range(x, (lo, hi));
            if b_far < own_near - FRONT_MARGIN {
                masks[row] &= !covered;
            } else if !(b_near > own_far + FRONT_MARGIN) {
                let open = mask & covered;
                let (k0, k1) = mask_span(open);
                // the same test over the span of the cells in question only: along a row both entry
                // curves are convex in y (the windward arc of an ellipse), so over the span the
                // blocker's largest entry and the own surface's largest are at its end cells. A
                // ray that misses by round-off (NaN) fails both tests: decided cell by cell.
                if k1 > k0 + 1 {
                    let ends = [ys[k0], ys[k1]];
                    let (mut e_b, mut e_o) = ([0.0; 2], [0.0; 2]);
                    b.row_entries(x, &ends, &mut e_b);
                    own.q.row_entries(x, &ends, &mut e_o);
                    if e_b[0] < own_near - FRONT_MARGIN && e_b[1] < own_near - FRONT_MARGIN {
                        masks[row] &= !open;
                        continue;
                    }
                    if b_near > e_o[0] + FRONT_MARGIN && b_near > e_o[1] + FRONT_MARGIN {
                        continue;
                    }
                }
                // solve the rays over the span of the cells in question only
                let s_own = own.solve(row, (k0, k1));
                b.row_entries(x, &ys[k0..=k1], &mut s_blocker[k0..=k1]);
                // a missed ray's NaN compares false: not shaded (cells outside `open`, whose entries
                // are stale, are masked off)
                masks[row] &= !(open & compare_mask(|k| s_blocker[k] < s_own[k]));
            }
        }
    }
    let (mut cells, mut sum_i, mut sum_j) = (0u32, 0i64, 0i64);
    for (row, mask) in masks.iter().enumerate() {
        let count = mask.count_ones();
        cells += count;
        sum_i += (row as i32 - GRID_STEPS) as i64 * count as i64;
        sum_j += cells_of(*mask).map(i64::from).sum::<i64>();
    }
    let cells = cells as f64;
    let da = u[0].norm() * u[1].norm() / (GRID_STEPS * GRID_STEPS) as f64;
    // windward points c0 + x u1 + y u2 + s e3: the e3 part has no moment (the force is along e3)
    let arm = (c0 - cg) * cells + u[0] * (GRID_H * sum_i as f64) + u[1] * (GRID_H * sum_j as f64);
    Some(GridGeometry { cells, cell_area: da, arm })
}

/// Grid cells in one row of the grid (`j = -GRID_STEPS..=GRID_STEPS`), each a bit of a row mask.
const CELLS_PER_ROW: usize = (2 * GRID_STEPS + 1) as usize;

/// The cells `j` of a row mask, in increasing order.
fn cells_of(mut mask: u32) -> impl Iterator<Item = i32> {
    std::iter::from_fn(move || {
        (mask != 0).then(|| {
            let k = mask.trailing_zeros();
            mask &= mask - 1;
            k as i32 - GRID_STEPS
        })
    })
}

/// Grid spacing in silhouette coordinates, `GRID_SHRINK / GRID_STEPS`.
const GRID_H: f64 = GRID_SHRINK / GRID_STEPS as f64;

/// The grid coordinates `h k`, `k = -GRID_STEPS..=GRID_STEPS`, of the rows (`x`) and of the cells in
/// a row (`y`), in increasing order (`h` = `GRID_SHRINK / GRID_STEPS`).
const GRID_COORDS: [f64; CELLS_PER_ROW] = {
    let mut ys = [0.0; CELLS_PER_ROW];
    let mut k = 0;
    while k < CELLS_PER_ROW {
        ys[k] = GRID_H * (k as i32 - GRID_STEPS) as f64;
        k += 1;
    }
    ys
};

/// Each row's mask of the cells whose ray hits the ellipsoid: grid point inside the unit circle,
/// `x^2 + y^2 <= 1` (the same for every ellipsoid, in its silhouette's coordinates).
const ROW_MASKS: [u32; CELLS_PER_ROW] = {
    let mut masks = [0u32; CELLS_PER_ROW];
    let mut i = 0;
    while i < CELLS_PER_ROW {
        let x = GRID_COORDS[i];
        let mut k = 0;
        while k < CELLS_PER_ROW {
            let y = GRID_COORDS[k];
            if x * x + y * y <= 1.0 {
                masks[i] |= 1 << k;
            }
            k += 1;
        }
        i += 1;
    }
    masks
};

/// The first and last cell of a non-empty row mask.
#[inline]
fn mask_span(mask: u32) -> (usize, usize) {
    (mask.trailing_zeros() as usize, 31 - mask.leading_zeros() as usize)
}

/// The row mask of the cells with `lo <= y_k <= hi` (`None` if none), `y_k` the grid coordinates:
/// the cells from the first with `!(y_k < lo)` to the last with `y_k <= hi` (the coordinates
/// increase), compared branch-free over the whole row (a bisection mispredicts its branches).
#[inline]
fn interval_mask(lo: f64, hi: f64) -> Option<u32> {
    let ys = &GRID_COORDS;
    let mask = compare_mask(|k| !(ys[k] < lo) & (ys[k] <= hi));
    (mask != 0).then_some(mask)
}

/// The row mask with bit `k` set where `test(k)` holds, `k = 0..CELLS_PER_ROW` (branch-free, so the
/// row's comparisons vectorise).
#[inline]
fn compare_mask(test: impl Fn(usize) -> bool) -> u32 {
    (0..CELLS_PER_ROW).fold(0, |m, k| m | (u32::from(test(k)) << k))
}

/// ATB's entire-area method (see the module documentation): the wind load of pressure `p` [Pa,
/// world frame] on ellipsoid `e` of a body whose C.G. is at `cg`, exposed beyond `plane`.
pub fn area_load(e: &PosedEllipsoid, cg: &Vector3<f64>, plane: &ContactPlane, p: &Vector3<f64>) -> WindLoad {
    let pn = p.norm();
    if pn == 0.0 || !pn.is_finite() || wholly_sheltered(e, plane) {
        return WindLoad::default();
    }
    let f = p / pn;
    let n = plane.normal.into_inner();
    let m = e.form();
    let q = f.dot(&(m * f));
    let full = std::f64::consts::PI * e.semi_axes.product() * q.sqrt();
    let h = e.extent(&n);
    let d = -plane.height(&e.centre);
    let b = (h * h - n.dot(&f).powi(2) / q).max(0.0).sqrt();
    let s = ((b - d) / (b + h)).max(0.0);
    if s >= 1.0 {
        return WindLoad::default();
    }
    let area = (1.0 - s * s) * full;
    // M^-1 n = R A^2 R^T n
    let nb = e.rotation.inverse_transform_vector(&n);
    let minv_n = e.rotation.transform_vector(&e.semi_axes.component_mul(&e.semi_axes).component_mul(&nb));
    let at = e.centre - minv_n * (s / h);
    let force = p * area;
    WindLoad { force, moment: (at - cg).cross(&force), area }
}
