//! Analytic inverse kinematics of the UR arm family, exact and complete: all eight branches,
//! each verified by forward kinematics, plus the velocity and acceleration inverse.
//!
//! Works for any [`DhTable`] of the UR shape (standard DH, twists `[pi/2, 0, 0, pi/2, -pi/2, 0]`,
//! nonzero `d1, a2, a3, d4, d5, d6`, all other lengths and the joint offsets zero; see
//! [`is_ur_shape`]).
//!
//! # Derivation (standard DH, UR's own convention)
//!
//! With `x1 = (c1, s1, 0)`, `y1 = (0, 0, 1)`, `z1 = (s1, -c1, 0)` (the axes of DH frame 1;
//! `z1` is the common direction of joints 2, 3 and 4), the chain gives
//!
//! * wrist-2 centre (origin of frame 5): `p5 = (0, 0, d1) + R x1 + H y1 + d4 z1` with
//!   `R = a2 c2 + a3 c23 + d5 s234` and `H = a2 s2 + a3 s23 - d5 c234`;
//! * `z4 = s234 x1 - c234 y1`, `y5 = -z4`, `z6 = z5 = -s5 x4 + c5 z1` with
//!   `x4 = c234 x1 + s234 y1`;
//! * `x6 . z1 = c6 s5`, `y6 . z1 = -s6 s5`, and `s6 x6 + c6 y6 = y5 = -z4` (for every `q5`);
//! * with `x5 = c5 x4 + s5 z1`: `x6 = c6 x5 - s6 z4`, `y6 = -s6 x5 - c6 z4`, and the flange
//!   origin `p6 = p5 + d6 z5`. This closed form (`ur_wrist`, `ur_arm`) needs only the sines and
//!   cosines of `q1`, `q2`, `q23`, `q234`, `q5`, `q6`; it equals the composed chain
//!   ([`ChainFrames`]) to rounding (tested to 1e-15 for the URe tables).
//!
//! # Solution order
//!
//! For the flange target `T = target * tool^-1` (rotation columns `x6, y6, z6`, position `p`):
//!
//! 1. `p5 = p - d6 z6`. `p5 . z1 = d4` gives, with `rho = |p5_xy|`, `phi = atan2(p5y, p5x)`,
//!    `q1 = phi + pi/2 + s_sign * acos(d4 / rho)` (INTERFACE.md's formula; shoulder bit `s = 0`
//!    for `s_sign = +1`). `acos` is evaluated as `atan2(sqrt((rho - d4)(rho + d4)), d4)`, which
//!    stays accurate as `rho -> d4` (the shoulder singularity, where both branches coincide).
//!    `rho < d4` (beyond a rounding margin) is unreachable.
//! 2. `c5 = z6 . z1`, `|s5| = |(z6 . x1, z6 . y1)|` (both from the target, so `q5` is accurate
//!    near 0 and pi as well); `q5 = +atan2(|s5|, c5)` for wrist bit `w = 0`, `-atan2(..)` for
//!    `w = 1`.
//! 3. `q6 = atan2(-sign(s5) y6 . z1, sign(s5) x6 . z1)`. At the wrist singularity
//!    (`|s5| < 1e-9`) joint 6 is free: `q5` = exactly 0 or pi, only the `w = 0` branches exist
//!    (the `w = 1` twins coincide with them), and `q6` = the reference's joint 6, or, when the
//!    arm cannot reach the wrist with that value (`q234` follows `q6`, and with it the elbow's
//!    target), the nearest value for which it can (the arm then stretched or folded); see
//!    `free_joint_6`. The residual is then at most the target's own tilt `|s5| < 1e-9`.
//! 4. `v = s6 x6 + c6 y6 = -z4`, so `q234 = atan2(-v . x1, v . y1)`.
//! 5. The planar two-link problem for joints 2 and 3: `X = p5 . x1 - d5 s234`,
//!    `Y = p5z - d1 + d5 c234`, `D = hypot(X, Y)`. With `u = 1 - c3 = ((a2+a3)^2 - D^2) / (2 a2 a3)`
//!    and `w' = 1 + c3 = (D^2 - (a2-a3)^2) / (2 a2 a3)`, both formed from factored differences,
//!    `q3 = +-2 atan2(sqrt(u), sqrt(w'))` (elbow bit `e = 0` for `+`), accurate with the elbow
//!    stretched or folded; slightly negative `u`, `w'` (rounding) are clamped and the FK check
//!    decides. `q2 = atan2(Y, X) - atan2(a3 s3, a2 + a3 c3)`, `q4 = q234 - q2 - q3`.
//!    The `w = 1` twin of a wrist solution is `-q5`, `q6 + pi`, `q234 + pi` (so steps 2-4 take
//!    three `atan2` per shoulder branch), and `q2` is one `atan2` of the angle difference.
//! 6. Every candidate (angles wrapped to (-pi, pi]) is checked by FK of the TCP against the target:
//!    the closed form above, fed with the sines and cosines the construction already has instead
//!    of `sin`/`cos` of the angles: each `(sin, cos)` of an `atan2(y, x)` is `(y, x) / |(y, x)|`
//!    (`s1, c1` by the angle-sum formula from `phi` and `alpha`'s; `c3 = (w' - u) / (w' + u)`,
//!    `s3 = 2 sqrt(u w') / (w' + u)`; `q23` by the angle sum; the `w = 1` twins' negated). They
//!    are a few ulps from `sin`/`cos` of the returned angles, i.e. ~1e-16 m, far below the
//!    tolerance (the tests verify every returned solution again by the plain FK of its angles).
//!    The rotation and the part of the position that do not depend on `q2, q3` are shared by
//!    the two elbow branches; the orientation residual `atan2(s, c)` is taken as `s / c`, equal
//!    to rounding wherever it matters (below 1e-9). A candidate whose residual exceeds 1e-14 (or
//!    is NaN) is checked again by the composed chain from `sin`/`cos` of its angles and refined
//!    by up to two Newton steps on that exact FK residual (6x6 geometric Jacobian, LU; at the
//!    wrist singularity least squares on joints 1-4 with joints 5 and 6 held), a step being kept
//!    only if it lowers the residual (`polish`, out of line: rare). It is exact when the residual
//!    is below 1e-9 m and 1e-9 rad.
//! 7. Branch numbers `b = 1 + 4 s + 2 w + e` are recomputed from each exact solution
//!    ([`branch_of`]'s rule; the shoulder bit from the FK's wrist-2 centre, where
//!    `q1 - phi - pi/2 = atan2(-R, d4)`); solutions that are not distinct (no joint differs by more than 1e-6 rad
//!    modulo 2 pi) are merged into the lowest branch number, the others left empty.
//!
//! Everything is fixed-size (no heap allocation) in [`solve`], [`nearest`], [`shift_towards`] and
//! [`joint_rates`].

use super::fk::{ChainFrames, Frame, JointTrig};
use super::jacobian::{jacobian_at, TcpKinematics};
use super::math;
use super::params::DhTable;
use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A solution is exact when its TCP position is within this distance of the target (m).
pub const EXACT_POSITION: f64 = 1e-9;
/// ... and its orientation within this angle (rad).
pub const EXACT_ORIENTATION: f64 = 1e-9;
/// Two solutions are distinct when some joint differs by more than this (rad, modulo 2 pi).
pub const DISTINCT: f64 = 1e-6;
/// Wrist singularity: `|sin q5|` below this makes joint 6 free.
pub const WRIST_SINGULAR: f64 = 1e-9;
/// Below this `|det J|` (m3) the rates use damped least squares.
pub const DAMPED_DET: f64 = 1e-9;
/// Damping of the least-squares rates: `J^T (J J^T + DAMPING I)^-1`.
pub const DAMPING: f64 = 1e-6;

/// Residual above which a candidate is polished by Newton steps.
const REFINE_ABOVE: f64 = 1e-14;
/// Rounding margin (m) within which a wrist centre just inside the shoulder cylinder, or just
/// beyond the elbow's reach, is clamped onto it (the FK check then decides).
const CLAMP_MARGIN: f64 = 1e-8;

/// The eight branches of one pose. Branch `b` (1..8) is at index `b - 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolutions {
    /// Joint angles wrapped to (-pi, pi]; zeros where `valid` is false.
    pub q: [Vector6<f64>; 8],
    pub valid: [bool; 8],
    /// Number of valid branches (0..8).
    pub count: usize,
    /// TCP position residual of each valid solution (m); 0 where invalid.
    pub position_error: [f64; 8],
    /// TCP orientation residual of each valid solution (rad); 0 where invalid.
    pub orientation_error: [f64; 8],
}

impl IkSolutions {
    /// No solution.
    pub fn empty() -> Self {
        IkSolutions {
            q: [Vector6::zeros(); 8],
            valid: [false; 8],
            count: 0,
            position_error: [0.0; 8],
            orientation_error: [0.0; 8],
        }
    }

    /// Branch `b` (1..8), if it holds a solution.
    pub fn branch(&self, b: usize) -> Option<&Vector6<f64>> {
        if (1..=8).contains(&b) && self.valid[b - 1] {
            Some(&self.q[b - 1])
        } else {
            None
        }
    }

    /// The valid solutions as `(branch 1..8, q)`, in branch order.
    pub fn iter(&self) -> impl Iterator<Item = (usize, &Vector6<f64>)> + '_ {
        (0..8)
            .filter(move |&i| self.valid[i])
            .map(move |i| (i + 1, &self.q[i]))
    }
}

/// Joint rates from a TCP twist and acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointRates {
    pub qd: Vector6<f64>,
    pub qdd: Vector6<f64>,
    /// True when `|det J| < DAMPED_DET` and damped least squares was used.
    pub damped: bool,
}

/// Angle wrapped to (-pi, pi].
#[inline]
pub fn wrap_angle(x: f64) -> f64 {
    if x > -PI && x <= PI {
        return x; // the common case (atan2 results), without a floating-point remainder
    }
    wrap_angle_far(x)
}

/// [`wrap_angle`] outside (-pi, pi]. Out of line, so the remainder is not evaluated
/// speculatively (and then discarded) on the common path.
#[cold]
#[inline(never)]
fn wrap_angle_far(x: f64) -> f64 {
    let y = math::rem_euclid(x, TAU);
    if y > PI {
        y - TAU
    } else {
        y
    }
}

/// Every angle wrapped to (-pi, pi].
#[inline]
pub fn wrap_q(q: &Vector6<f64>) -> Vector6<f64> {
    q.map(wrap_angle)
}

/// INTERFACE.md's distinctness: some joint differs by more than [`DISTINCT`] modulo 2 pi.
#[inline]
pub fn distinct(a: &Vector6<f64>, b: &Vector6<f64>) -> bool {
    (0..6).any(|j| wrap_angle(a[j] - b[j]).abs() > DISTINCT)
}

/// [`distinct`] for joint vectors whose angles lie in [-pi, pi] (the candidates): a difference
/// `d` in [-2 pi, 2 pi] wraps to `|d|` or `2 pi - |d|` in magnitude, both exact, so this equals
/// `distinct` exactly, without its remainder.
#[inline]
fn distinct_wrapped(a: &Vector6<f64>, b: &Vector6<f64>) -> bool {
    // (All six joints without an early exit: the exit's branches mispredicted ~6 times per solve.)
    (0..6).fold(false, |any, j| {
        let d = (a[j] - b[j]).abs();
        let m = math::select(d > PI, TAU - d, d);
        any | (m > DISTINCT)
    })
}

/// `b = 1 + 4 s + 2 w + e`.
#[inline]
pub fn branch_number(shoulder: usize, wrist: usize, elbow: usize) -> usize {
    1 + 4 * shoulder + 2 * wrist + elbow
}

/// Does the table have the UR shape this solver assumes?
pub fn is_ur_shape(dh: &DhTable) -> bool {
    let sa = [1.0, 0.0, 0.0, 1.0, -1.0, 0.0];
    let ca = [0.0, 1.0, 1.0, 0.0, 0.0, 1.0];
    let zero_a = [0, 3, 4, 5].iter().all(|&i| dh.rows[i].a == 0.0);
    let zero_d = dh.rows[1].d == 0.0 && dh.rows[2].d == 0.0;
    let twists = (0..6).all(|i| dh.sin_alpha[i] == sa[i] && dh.cos_alpha[i] == ca[i]);
    let no_offsets = dh.rows.iter().all(|r| r.offset == 0.0);
    let nonzero = [dh.d(0), dh.a(1), dh.a(2), dh.d(3), dh.d(4), dh.d(5)]
        .iter()
        .all(|v| *v != 0.0 && v.is_finite());
    zero_a && zero_d && twists && no_offsets && nonzero
}

fn shoulder_bit_at(q1: f64, p5: &Vector3<f64>) -> usize {
    // q1 - phi - pi/2 = s_sign * acos(d4 / rho), acos in [0, pi]. At the shoulder singularity
    // (acos = 0) the sign is rounding: within 1e-9 rad both branches coincide, and the lower
    // branch number (s = 0) holds the solution.
    if wrap_angle(q1 - math::atan2(p5.y, p5.x) - FRAC_PI_2) < -1e-9 {
        1
    } else {
        0
    }
}

fn branch_from(q: &Vector6<f64>, p5: &Vector3<f64>) -> usize {
    let s = shoulder_bit_at(q[0], p5);
    let w = usize::from(wrap_angle(q[4]) < 0.0);
    let e = usize::from(wrap_angle(q[2]) < 0.0);
    branch_number(s, w, e)
}

/// The branch number (1..8) of a joint vector, from INTERFACE.md's bit definitions (the shoulder
/// bit from the wrist-2 centre of its own FK).
pub fn branch_of(dh: &DhTable, q: &Vector6<f64>) -> usize {
    let chain = ChainFrames::new(dh, q);
    branch_from(q, &chain.frames[5].pos)
}

/// Rotation angle between two rotation matrices, `atan2(|vee(E - E^T)| / 2, (tr E - 1) / 2)`
/// with `E = a^T b`: accurate near 0 and robust up to pi, no conversion needed.
#[inline]
fn angle_between_fast(a: &nalgebra::Matrix3<f64>, b: &nalgebra::Matrix3<f64>) -> f64 {
    let e = a.transpose() * b;
    let v = Vector3::new(
        e[(2, 1)] - e[(1, 2)],
        e[(0, 2)] - e[(2, 0)],
        e[(1, 0)] - e[(0, 1)],
    );
    math::atan2(0.5 * v.norm(), 0.5 * (e.trace() - 1.0))
}

/// `(position error (m), orientation error (rad))` of `pose` against `target`.
#[inline]
pub fn pose_error(pose: &Frame, target: &Frame) -> (f64, f64) {
    (
        (pose.pos - target.pos).norm(),
        angle_between_fast(&pose.rot, &target.rot),
    )
}

/// FK of one candidate and its residual.
struct Evaluated {
    chain: ChainFrames,
    tcp: Frame,
    pos_err: f64,
    rot_err: f64,
}

impl Evaluated {
    fn new(dh: &DhTable, trig: JointTrig, target: &Frame, tool: &Frame) -> Self {
        let chain = ChainFrames::from_trig(dh, trig);
        let tcp = chain.flange().compose(tool);
        let (pos_err, rot_err) = pose_error(&tcp, target);
        Evaluated {
            chain,
            tcp,
            pos_err,
            rot_err,
        }
    }

    /// Scalar residual for comparisons (NaN compares as worst).
    fn worst(&self) -> f64 {
        let w = self.pos_err.max(self.rot_err);
        if w.is_nan() {
            f64::INFINITY
        } else {
            w
        }
    }

    fn exact(&self) -> bool {
        self.pos_err < EXACT_POSITION && self.rot_err < EXACT_ORIENTATION
    }
}

/// Up to two Newton steps on the TCP residual; a step is kept only if it lowers the residual.
/// With `pinned_wrist` (the wrist singularity, joint 6 chosen, joint 5 exactly 0 or pi) only
/// joints 1-4 move, by least squares (`J` is singular there, but its first four columns are not).
fn refine(
    dh: &DhTable,
    mut q: Vector6<f64>,
    mut ev: Evaluated,
    target: &Frame,
    tool: &Frame,
    pinned_wrist: bool,
) -> (Vector6<f64>, Evaluated) {
    for _ in 0..2 {
        if ev.worst() <= REFINE_ABOVE {
            break;
        }
        let j = jacobian_at(&ev.chain, &ev.tcp.pos);
        let dp = target.pos - ev.tcp.pos;
        // Small rotation error in the base frame: vee of the skew part of R_t R^T.
        let e = target.rot * ev.tcp.rot.transpose();
        let dw = 0.5
            * Vector3::new(
                e[(2, 1)] - e[(1, 2)],
                e[(0, 2)] - e[(2, 0)],
                e[(1, 0)] - e[(0, 1)],
            );
        let rhs = Vector6::new(dp.x, dp.y, dp.z, dw.x, dw.y, dw.z);
        let dq = if pinned_wrist {
            let j4 = j.fixed_columns::<4>(0);
            let normal: Matrix4<f64> = j4.transpose() * j4;
            let Some(d) = normal.lu().solve(&(j4.transpose() * rhs)) else {
                break;
            };
            Vector6::new(d[0], d[1], d[2], d[3], 0.0, 0.0)
        } else {
            let Some(d) = j.lu().solve(&rhs) else { break };
            d
        };
        let step = dq.norm();
        if step.is_nan() || step >= 1e-3 {
            break;
        }
        let mut q_new = wrap_q(&(q + dq));
        if pinned_wrist {
            q_new[4] = q[4];
            q_new[5] = q[5];
        }
        let ev_new = Evaluated::new(dh, JointTrig::new(dh, &q_new), target, tool);
        if ev_new.worst() < ev.worst() {
            q = q_new;
            ev = ev_new;
        } else {
            break;
        }
    }
    (q, ev)
}

/// Constants of the planar two-link problem (joints 2 and 3) and the wrist offset.
struct Arm {
    d1: f64,
    d5: f64,
    two_a2a3: f64,
    /// `|a2 + a3|`: largest reach.
    sum: f64,
    /// `|a2 - a3|`: smallest reach.
    diff: f64,
}

impl Arm {
    fn new(dh: &DhTable) -> Self {
        let (a2, a3) = (dh.a(1), dh.a(2));
        Arm {
            d1: dh.d(0),
            d5: dh.d(4),
            two_a2a3: 2.0 * a2 * a3,
            sum: (a2 + a3).abs(),
            diff: (a2 - a3).abs(),
        }
    }
}

/// Joint 6 at the wrist singularity (`z6 = +-z1`, `c5 = +-1`), where it is free: the rotation
/// about `z1` fixes only `q234 = C - eps q6` (`eps = sign c5`, `C` the value of `q234` at
/// `q6 = 0`). Joint 6 takes the value nearest `reference6` for which the arm still reaches its
/// wrist: `q234 = psi` puts the elbow target on a circle of radius `d5` about
/// `(cx, cy) = (p5 . x1, p5z - d1)`, at distance `D` from the shoulder with
/// `D^2 = c^2 + d5^2 + 2 d5 c cos(psi - psi0)`; `diff <= D <= sum` is an interval of
/// `|psi - psi0|`. Returns `None` when no value of joint 6 reaches.
fn free_joint_6(
    arm: &Arm,
    x1: &Vector3<f64>,
    y6: &Vector3<f64>,
    p5: &Vector3<f64>,
    c5: f64,
    reference6: f64,
) -> Option<f64> {
    let eps = if c5 >= 0.0 { 1.0 } else { -1.0 };
    let c_ang = math::atan2(-y6.dot(x1), y6.z); // q234 at q6 = 0 (v = y6)
    let psi_ref = c_ang - eps * reference6;
    let (cx, cy) = (p5.dot(x1), p5.z - arm.d1);
    let c = math::hypot(cx, cy);
    let d5 = arm.d5;
    let span = 2.0 * d5.abs() * c;
    if !span.is_finite() || !psi_ref.is_finite() {
        return None;
    }
    let keep = Some(wrap_angle(reference6));
    if span < 1e-12 {
        // The circle is centred on the shoulder: the reach does not depend on psi.
        let reach = d5.abs();
        let reaches = reach - arm.sum <= CLAMP_MARGIN && arm.diff - reach <= CLAMP_MARGIN;
        return if reaches { keep } else { None };
    }
    // With d5 < 0 the circle is traversed the other way round: fold the sign into psi0.
    let psi0 = if d5 >= 0.0 {
        math::atan2(-cx, cy)
    } else {
        math::atan2(cx, -cy)
    };
    let (outer, inner) = (arm.sum + CLAMP_MARGIN, (arm.diff - CLAMP_MARGIN).max(0.0));
    let hi = (outer * outer - c * c - d5 * d5) / span; // need cos(psi - psi0) <= hi
    let lo = (inner * inner - c * c - d5 * d5) / span; // and cos(psi - psi0) >= lo
    if hi < -1.0 || lo > 1.0 {
        return None;
    }
    // Exact bounds (without the margin) for the clamp, so a clamped psi lands on the edge.
    let hi_exact = ((arm.sum * arm.sum - c * c - d5 * d5) / span).clamp(-1.0, 1.0);
    let lo_exact = ((arm.diff * arm.diff - c * c - d5 * d5) / span).clamp(-1.0, 1.0);
    let (dmin, dmax) = (
        math::acos(hi_exact),
        math::acos(lo_exact).max(math::acos(hi_exact)),
    );
    let delta = wrap_angle(psi_ref - psi0);
    if delta.abs() >= dmin && delta.abs() <= dmax {
        return keep; // the reference's value reaches: keep it exactly
    }
    let mag = delta.abs().clamp(dmin, dmax);
    let psi = psi0 + if delta < 0.0 { -mag } else { mag };
    Some(wrap_angle(eps * (c_ang - psi)))
}

#[derive(Clone, Copy)]
struct Candidate {
    q: Vector6<f64>,
    /// Branch recomputed from the solution.
    branch: usize,
    /// Branch the construction aimed at.
    intended: usize,
    pos_err: f64,
    rot_err: f64,
}

/// A sine and cosine `(s, c)` of one angle.
type SinCos = (f64, f64);

/// `(y, x) / |(y, x)|`: the sine and cosine of `atan2(y, x)` to a few ulps, without evaluating
/// them (`|(y, x)|` must neither overflow nor underflow to zero, true for the construction's
/// arguments of finite targets; otherwise the result is NaN or infinite and the FK check fails).
#[inline]
fn unit_pair(y: f64, x: f64) -> SinCos {
    let inv = 1.0 / (x * x + y * y).sqrt();
    (y * inv, x * inv)
}

/// [`wrap_angle`] for a sum of a few wrapped angles, without the floating-point remainder: one
/// turn off (`x -+ 2 pi` is exact for `pi <= |x| <= 4 pi`, so this equals `wrap_angle` to
/// rounding; exactly for `|x| <= 2 pi`).
#[inline]
fn wrap_sum(x: f64) -> f64 {
    // (Selects, not branches: the sign of a random sum mispredicted 4 branches per solve.)
    let y = math::select(x > PI, x - TAU, math::select(x <= -PI, x + TAU, x));
    if (y > -PI) & (y <= PI) {
        y
    } else {
        wrap_angle(x)
    }
}

/// [`wrap_angle`] of an `atan2` result (in [-pi, pi]).
#[inline]
fn wrap_atan2(x: f64) -> f64 {
    if x == -PI {
        PI
    } else {
        x // NaN stays NaN
    }
}

/// `x + pi` wrapped to (-pi, pi], for `x` in [-pi, pi] (a tiny positive `x` gives pi, not the
/// rounded `x - pi = -pi`).
#[inline]
fn half_turn(x: f64) -> f64 {
    let y = if x > 0.0 { x - PI } else { x + PI };
    if y == -PI {
        PI
    } else {
        y // NaN stays NaN
    }
}

/// The part of the closed-form UR flange pose that does not depend on joints 2 and 3 alone:
/// the flange rotation and the flange position minus the planar arm's contribution.
#[derive(Clone, Copy, Debug)]
struct UrWrist {
    /// `x1 = (c1, s1, 0)`.
    x1: Vector3<f64>,
    /// Flange rotation (columns `x6, y6, z6`).
    rot: Matrix3<f64>,
    /// `(0, 0, d1) + d4 z1 + d5 z4 + d6 z5`.
    offset: Vector3<f64>,
}

/// Closed-form FK of the UR shape (module docs), from joint 1, the sum `q234` and joints 5, 6:
/// `x4 = c234 x1 + s234 y1`, `z4 = s234 x1 - c234 y1`, `x5 = c5 x4 + s5 z1`,
/// `z6 = z5 = -s5 x4 + c5 z1`, `x6 = c6 x5 - s6 z4`, `y6 = -s6 x5 - c6 z4`.
#[inline]
fn ur_wrist(
    dh: &DhTable,
    (s1, c1): SinCos,
    (s234, c234): SinCos,
    (s5, c5): SinCos,
    (s6, c6): SinCos,
) -> UrWrist {
    let x1 = Vector3::new(c1, s1, 0.0);
    let z1 = Vector3::new(s1, -c1, 0.0);
    let x4 = Vector3::new(c234 * c1, c234 * s1, s234);
    let z4 = Vector3::new(s234 * c1, s234 * s1, -c234);
    let x5 = x4 * c5 + z1 * s5;
    let z5 = z1 * c5 - x4 * s5;
    let x6 = x5 * c6 - z4 * s6;
    let y6 = -(x5 * s6 + z4 * c6);
    let offset = z1 * dh.d(3) + z4 * dh.d(4) + z5 * dh.d(5) + Vector3::new(0.0, 0.0, dh.d(0));
    UrWrist {
        x1,
        rot: Matrix3::from_columns(&[x6, y6, z5]),
        offset,
    }
}

/// The planar arm's part of the flange position: `R' x1 + H' y1` with `R' = a2 c2 + a3 c23` and
/// `H' = a2 s2 + a3 s23`, returned as `(R', H')`.
#[inline]
fn ur_arm(dh: &DhTable, (s2, c2): SinCos, (s23, c23): SinCos) -> (f64, f64) {
    let (a2, a3) = (dh.a(1), dh.a(2));
    (a2 * c2 + a3 * c23, a2 * s2 + a3 * s23)
}

/// Closed-form flange pose of the UR shape from the sines and cosines of `q1, q2, q2 + q3,
/// q2 + q3 + q4, q5, q6` (equal to [`ChainFrames`]' flange to rounding; tested).
#[cfg(test)]
fn ur_flange(
    dh: &DhTable,
    t1: SinCos,
    t2: SinCos,
    t23: SinCos,
    t234: SinCos,
    t5: SinCos,
    t6: SinCos,
) -> Frame {
    let w = ur_wrist(dh, t1, t234, t5, t6);
    let (r, h) = ur_arm(dh, t2, t23);
    Frame {
        rot: w.rot,
        pos: w.offset + Vector3::new(r * w.x1.x, r * w.x1.y, h),
    }
}

/// `(sin, cos)` of the rotation angle between two rotations given by their columns, from
/// `sum_k a_k x b_k = 2 sin(angle) axis` and `sum_k a_k . b_k = 1 + 2 cos(angle)`.
#[inline]
fn rotation_gap(a: &Matrix3<f64>, b: &Matrix3<f64>) -> SinCos {
    let mut v = Vector3::zeros();
    let mut tr = 0.0;
    for k in 0..3 {
        let (ak, bk) = (a.column(k), b.column(k));
        v += ak.cross(&bk);
        tr += ak.dot(&bk);
    }
    (0.5 * v.norm(), 0.5 * (tr - 1.0))
}

/// The sines and cosines of one wrist solution `(q5, q6, q234)` of a shoulder branch.
#[derive(Clone, Copy)]
struct WristSolution {
    q5: f64,
    q6: f64,
    q234: f64,
    t5: SinCos,
    t6: SinCos,
    t234: SinCos,
}

/// The wrist at the wrist singularity (`z6 = +-z1`): `q5` exactly 0 or pi, `q6` from
/// [`free_joint_6`], `q234` from it. Out of line (rare), like [`polish`].
#[cold]
#[inline(never)]
fn singular_wrist(
    arm: &Arm,
    flange: &Frame,
    x1: &Vector3<f64>,
    p5: &Vector3<f64>,
    c5_target: f64,
    reference6: f64,
) -> Option<WristSolution> {
    let x6: Vector3<f64> = flange.rot.column(0).into_owned();
    let y6: Vector3<f64> = flange.rot.column(1).into_owned();
    let q5 = if c5_target >= 0.0 { 0.0 } else { PI };
    let q6 = free_joint_6(arm, x1, &y6, p5, c5_target, reference6)?;
    let (s6, c6) = math::sin_cos(q6);
    let v = x6 * s6 + y6 * c6;
    let (y, x) = (-v.dot(x1), v.z);
    Some(WristSolution {
        q5,
        q6,
        q234: math::atan2(y, x),
        t5: math::sin_cos(q5),
        t6: (s6, c6),
        t234: unit_pair(y, x),
    })
}

/// A candidate whose closed-form residual exceeds [`REFINE_ABOVE`] (or is NaN): verified again
/// by the full chain from `sin`, `cos` of `q`, polished by [`refine`], kept if exact. Out of
/// line, so its sines and cosines are not evaluated speculatively on the common path.
#[cold]
#[inline(never)]
fn polish(
    dh: &DhTable,
    q: Vector6<f64>,
    target: &Frame,
    tool: &Frame,
    pinned_wrist: bool,
    intended: usize,
) -> Option<Candidate> {
    let ev = Evaluated::new(dh, JointTrig::new(dh, &q), target, tool);
    let (q, ev) = refine(dh, q, ev, target, tool, pinned_wrist);
    if !ev.exact() || !q.iter().all(|v| v.is_finite()) {
        return None;
    }
    Some(Candidate {
        q,
        branch: branch_from(&q, &ev.chain.frames[5].pos),
        intended,
        pos_err: ev.pos_err,
        rot_err: ev.rot_err,
    })
}

/// All inverse-kinematics solutions for the TCP pose `target` (base frame) with tool offset
/// `tool` (flange frame). `reference` only matters at the wrist singularity, where joint 6 takes
/// the reference's value (wrapped), or the nearest value for which the arm reaches. See the
/// module docs for the solution order. `reference` must be finite.
pub fn solve(dh: &DhTable, target: &Frame, tool: &Frame, reference: &Vector6<f64>) -> IkSolutions {
    debug_assert!(is_ur_shape(dh), "ik::solve needs a UR-shaped DH table");
    let mut cands: [Option<Candidate>; 8] = [None; 8];

    let flange = target.compose(&tool.inverse());
    let (d1, a2, a3) = (dh.d(0), dh.a(1), dh.a(2));
    let (d4, d5, d6) = (dh.d(3), dh.d(4), dh.d(5));
    let x6: Vector3<f64> = flange.rot.column(0).into_owned();
    let y6: Vector3<f64> = flange.rot.column(1).into_owned();
    let z6: Vector3<f64> = flange.rot.column(2).into_owned();
    let p5 = flange.pos - z6 * d6;

    // Speed: every atan2 of steps 1-5 takes arguments formed algebraically (the sines and
    // cosines the later steps need are `unit_pair`s, never functions of an angle), so the twenty
    // of them run in two branch-free batches, `math::atan2_n` (the bits of `math::atan2`): one
    // for steps 1-4 of both shoulder bits, one for step 5 of every branch. Twenty scalar calls
    // mispredicted about 30 branches per solve on random targets.

    // Step 1: the shoulder angle.
    let rho = (p5.x * p5.x + p5.y * p5.y).sqrt();
    // rho^2 - d4^2; the finiteness test also rejects non-finite targets (NaN propagates here).
    let gap = (rho - d4.abs()) * (rho + d4.abs());
    if !gap.is_finite() || rho - d4.abs() < -CLAMP_MARGIN {
        return IkSolutions::empty();
    }
    let root = gap.max(0.0).sqrt();
    // atan2 lanes: phi = atan2(p5y, p5x), alpha = atan2(root, d4) = acos(d4 / rho), then per
    // shoulder bit s the lanes 2 + 3 s.. of q5, q6, q234.
    let (mut ys, mut xs) = ([0.0; 8], [0.0; 8]);
    (ys[0], xs[0]) = (p5.y, p5.x);
    (ys[1], xs[1]) = (root, d4);

    // q1 - pi/2 = phi +- alpha: s1 = cos(phi +- alpha), c1 = -sin(phi +- alpha), with
    // (cos, sin) phi = (p5x, p5y) / rho and (cos, sin) alpha = (d4, root) / |(d4, root)|.
    let scale = 1.0 / (rho * (d4 * d4 + root * root).sqrt());
    let mut t1 = [(0.0, 0.0); 2];
    let mut c5_target = [0.0; 2];
    // Per shoulder bit: the sines and cosines of q5, q6, q234 (w = 0).
    let mut twist = [[(0.0, 0.0); 3]; 2];
    let mut singular = [false; 2];
    for s in 0..2 {
        let sign = if s == 0 { 1.0 } else { -1.0 };
        let s1 = (p5.x * d4 - sign * p5.y * root) * scale;
        let c1 = -(p5.y * d4 + sign * p5.x * root) * scale;
        t1[s] = (s1, c1);
        let x1 = Vector3::new(c1, s1, 0.0);
        let z1 = Vector3::new(s1, -c1, 0.0);

        // Step 2: the wrist-2 angle, from the target's z axis.
        let c5 = z6.dot(&z1);
        let z6x1 = z6.dot(&x1);
        let s5_mag = (z6x1 * z6x1 + z6.z * z6.z).sqrt();
        singular[s] = s5_mag < WRIST_SINGULAR;
        c5_target[s] = c5;
        // Step 3: joint 6.
        let (y, x) = (-y6.dot(&z1), x6.dot(&z1));
        let (s6, c6) = unit_pair(y, x);
        // Step 4: q234 from y5 = -z4.
        let v = x6 * s6 + y6 * c6;
        let (y4, x4) = (-v.dot(&x1), v.z);
        let k = 2 + 3 * s;
        (ys[k], xs[k]) = (s5_mag, c5);
        (ys[k + 1], xs[k + 1]) = (y, x);
        (ys[k + 2], xs[k + 2]) = (y4, x4);
        twist[s] = [unit_pair(s5_mag, c5), (s6, c6), unit_pair(y4, x4)];
    }
    let angles = math::atan2_n(&ys, &xs);
    let (phi, alpha) = (angles[0], angles[1]);

    // Planar two-link constants (step 5).
    let arm = Arm::new(dh);
    let (two_a2a3, sum, diff) = (arm.two_a2a3, arm.sum, arm.diff);

    // Steps 2-4 for both wrist bits (the w = 1 twin: q5 negated, q6 and q234 a half turn
    // further, their sines and cosines negated), at index 2 s + w.
    let mut wrists: [Option<WristSolution>; 4] = [None; 4];
    for s in 0..2 {
        let (s1, c1) = t1[s];
        if singular[s] {
            // Joint 6 free; w = 1 coincides with w = 0 (both would take the same value).
            let x1 = Vector3::new(c1, s1, 0.0);
            wrists[2 * s] = singular_wrist(&arm, &flange, &x1, &p5, c5_target[s], reference[5]);
            continue;
        }
        let [a5, a6, a234] = [angles[2 + 3 * s], angles[3 + 3 * s], angles[4 + 3 * s]];
        let [(s5, c5), (s6, c6), (s234, c234)] = twist[s];
        let (q5, q6) = (a5, wrap_atan2(a6)); // q5 in (0, pi)
        wrists[2 * s] = Some(WristSolution {
            q5,
            q6,
            q234: a234,
            t5: (s5, c5),
            t6: (s6, c6),
            t234: (s234, c234),
        });
        wrists[2 * s + 1] = Some(WristSolution {
            q5: -q5,
            q6: half_turn(q6),
            q234: half_turn(a234),
            t5: (-s5, c5),
            t6: (-s6, -c6),
            t234: (-s234, -c234),
        });
    }

    // Step 5: the planar two-link problem of each wrist solution k = 2 s + w. atan2 lanes: k for
    // half of q3, 4 + 2 k + e for q2 (unused lanes keep a harmless pair).
    let (mut ys, mut xs) = ([1.0; 12], [2.0; 12]);
    // (sin q3 for e = 0, cos q3) of each wrist solution that the arm reaches.
    let mut planar: [Option<(f64, f64)>; 4] = [None; 4];
    for k in 0..4 {
        let Some(ws) = wrists[k] else { continue };
        let (s234, c234) = ws.t234;
        let (s1, c1) = t1[k / 2];
        let px = p5.dot(&Vector3::new(c1, s1, 0.0)) - d5 * s234;
        let py = p5.z - d1 + d5 * c234;
        let dist = (px * px + py * py).sqrt();
        if dist.is_nan() || dist - sum > CLAMP_MARGIN || diff - dist > CLAMP_MARGIN {
            continue;
        }
        let u = ((sum - dist) * (sum + dist) / two_a2a3).max(0.0); // 1 - c3
        let wp = ((dist - diff) * (dist + diff) / two_a2a3).max(0.0); // 1 + c3
        let (su, sw) = (u.sqrt(), wp.sqrt());
        (ys[k], xs[k]) = (su, sw);
        // cos q3 = (w' - u) / (w' + u), sin q3 = 2 sqrt(u w') / (w' + u) (for e = 0).
        let inv = 1.0 / (u + wp);
        let (s3_mag, c3) = (2.0 * su * sw * inv, (wp - u) * inv);
        for e in 0..2 {
            let s3 = if e == 0 { s3_mag } else { -s3_mag };
            // q2 = atan2(py, px) - atan2(a3 s3, a2 + a3 c3), as one atan2.
            let (ka, kb) = (a2 + a3 * c3, a3 * s3);
            let l = 4 + 2 * k + e;
            (ys[l], xs[l]) = (py * ka - px * kb, px * ka + py * kb);
        }
        planar[k] = Some((s3_mag, c3));
    }
    let angles = math::atan2_n(&ys, &xs);

    // The TCP offset in the flange frame, for the position residual.
    let tool_pos = tool.pos;
    for k in 0..4 {
        let (Some(ws), Some((s3_mag, c3))) = (wrists[k], planar[k]) else {
            continue;
        };
        let (s, w) = (k / 2, k % 2);
        let sign = if s == 0 { 1.0 } else { -1.0 };
        let q1 = wrap_sum(phi + FRAC_PI_2 + sign * alpha);
        let (s234, _) = ws.t234;
        let half = angles[k];

        // Step 6's closed-form FK: the parts shared by both elbow branches.
        let wrist_fk = ur_wrist(dh, t1[s], ws.t234, ws.t5, ws.t6);
        let (rot_s, rot_c) = rotation_gap(&wrist_fk.rot, &flange.rot);
        // atan2(rot_s, rot_c) equals rot_s / rot_c to rounding wherever it is small.
        let rot_err = if rot_c > 0.0 {
            rot_s / rot_c
        } else {
            f64::INFINITY
        };
        let base = wrist_fk.offset + wrist_fk.rot * tool_pos - target.pos;

        for e in 0..2 {
            // (half is in [0, pi/2]; the folded elbow's -pi is wrapped to pi.)
            let (q3, s3) = if e == 0 {
                (2.0 * half, s3_mag)
            } else {
                (wrap_atan2(-2.0 * half), -s3_mag)
            };
            let l = 4 + 2 * k + e;
            let q2 = wrap_atan2(angles[l]);
            let (s2, c2) = unit_pair(ys[l], xs[l]);
            let q4 = wrap_sum(ws.q234 - q2 - q3);
            let t23 = (s2 * c3 + c2 * s3, c2 * c3 - s2 * s3);
            // (q5, q6 are wrapped: (0, pi), its negative, exactly 0 or pi; wrapped atan2.)
            let q = Vector6::new(q1, q2, q3, q4, ws.q5, ws.q6);

            // Step 6: verify by the closed-form FK (from the construction's sines and
            // cosines, a few ulps from those of q).
            let (r, h) = ur_arm(dh, (s2, c2), t23);
            let arm_part = Vector3::new(r * wrist_fk.x1.x, r * wrist_fk.x1.y, h);
            let pos_err = (base + arm_part).norm();
            let intended = branch_number(s, w, e);
            let fast = pos_err <= REFINE_ABOVE && rot_err <= REFINE_ABOVE;
            let finite = q.iter().fold(true, |all, v| all & v.is_finite());
            let cand = if fast & finite {
                // The wrist-2 centre of this FK is at p5 . x1 = R, p5 . z1 = d4, so
                // shoulder_bit_at's wrap(q1 - phi - pi/2) = atan2(-R, d4).
                let big_r = r + d5 * s234;
                let shoulder = if d4 > 0.0 {
                    big_r > 1e-9 * d4
                } else {
                    big_r > 0.0
                };
                let branch = branch_number(
                    usize::from(shoulder),
                    usize::from(q[4] < 0.0),
                    usize::from(q[2] < 0.0),
                );
                Candidate {
                    q,
                    branch,
                    intended,
                    pos_err,
                    rot_err,
                }
            } else {
                let Some(c) = polish(dh, q, target, tool, singular[s], intended) else {
                    continue;
                };
                c
            };
            cands[intended - 1] = Some(cand);
        }
    }

    // Step 7: place by recomputed branch, lowest branch first, merging coincident solutions.
    // Candidates in order of (recomputed branch, intended branch): bit 8 (branch - 1) + index.
    let mut order: u64 = 0;
    for (i, c) in cands.iter().enumerate() {
        if let Some(c) = c {
            order |= 1 << (8 * (c.branch - 1) + i);
        }
    }
    let mut out = IkSolutions::empty();
    let mut placed = [0usize; 8];
    while order != 0 {
        let Some(c) = cands[order.trailing_zeros() as usize % 8] else {
            break; // (every set bit has a candidate)
        };
        order &= order - 1;
        let coincides = placed[..out.count]
            .iter()
            .any(|&k| !distinct_wrapped(&out.q[k], &c.q));
        if coincides {
            continue;
        }
        let slot = if !out.valid[c.branch - 1] {
            c.branch - 1
        } else if !out.valid[c.intended - 1] {
            c.intended - 1 // distinct solutions in one branch: cannot happen for exact solutions
        } else {
            continue;
        };
        out.q[slot] = c.q;
        out.valid[slot] = true;
        out.position_error[slot] = c.pos_err;
        out.orientation_error[slot] = c.rot_err;
        placed[out.count] = slot;
        out.count += 1;
    }
    out
}

/// Each angle shifted by a multiple of 2 pi to lie nearest its reference (no range limit).
#[inline]
fn shift_nearest(q: &Vector6<f64>, reference: &Vector6<f64>) -> Vector6<f64> {
    Vector6::from_fn(|j, _| q[j] + TAU * ((reference[j] - q[j]) / TAU).round())
}

/// INTERFACE.md's `q` output rule: each angle shifted by multiples of 2 pi to lie nearest its
/// reference and within [-2 pi, 2 pi]. Where the nearest representative lies outside that range,
/// the in-range representative nearest the reference is used instead and the flag is set.
pub fn shift_towards(q: &Vector6<f64>, reference: &Vector6<f64>) -> (Vector6<f64>, bool) {
    let mut out = shift_nearest(q, reference);
    let mut flagged = false;
    for j in 0..6 {
        let x = out[j];
        if x > TAU {
            // The largest in-range representative.
            let w = wrap_angle(x);
            out[j] = if w > 0.0 { w } else { w + TAU };
            flagged = true;
        } else if x < -TAU {
            let w = wrap_angle(x);
            out[j] = if w < 0.0 { w } else { w - TAU };
            flagged = true;
        }
    }
    (out, flagged)
}

/// The valid solution nearest `reference`: INTERFACE.md's metric, the Euclidean norm of the
/// joint difference after each angle is shifted by multiples of 2 pi towards the reference.
/// Returns the branch (1..8) and the shifted joint vector (apply [`shift_towards`] to it for the
/// `q` output's [-2 pi, 2 pi] rule). Ties go to the lower branch.
pub fn nearest(solutions: &IkSolutions, reference: &Vector6<f64>) -> Option<(usize, Vector6<f64>)> {
    let mut best: Option<(usize, Vector6<f64>, f64)> = None;
    for (b, q) in solutions.iter() {
        let shifted = shift_nearest(q, reference);
        let d = (shifted - reference).norm();
        if best.is_none_or(|(_, _, bd)| d < bd) {
            best = Some((b, shifted, d));
        }
    }
    best.map(|(b, q, _)| (b, q))
}

/// Joint velocity and acceleration for a TCP twist `v` and acceleration `a` at the configuration
/// of `k`: `qd = J^-1 v`, `qdd = J^-1 (a - Jdot qd)`; where `|det J| < DAMPED_DET` both use
/// `J^T (J J^T + DAMPING I)^-1` instead (`damped = true`).
pub fn joint_rates(k: &TcpKinematics, v: &Vector6<f64>, a: &Vector6<f64>) -> JointRates {
    let j = &k.jacobian;
    let lu = j.lu();
    if lu.determinant().abs() >= DAMPED_DET {
        if let Some(qd) = lu.solve(v) {
            let bias = k.jdot_qd(&qd);
            if let Some(qdd) = lu.solve(&(a - bias)) {
                return JointRates {
                    qd,
                    qdd,
                    damped: false,
                };
            }
        }
    }
    let jt = j.transpose();
    let m = j * jt + Matrix6::identity() * DAMPING;
    // J J^T + lambda I is symmetric positive definite (unless J holds non-finite values).
    let Some(chol) = m.cholesky() else {
        return JointRates {
            qd: Vector6::zeros(),
            qdd: Vector6::zeros(),
            damped: true,
        };
    };
    let qd = jt * chol.solve(v);
    let bias = k.jdot_qd(&qd);
    let qdd = jt * chol.solve(&(a - bias));
    JointRates {
        qd,
        qdd,
        damped: true,
    }
}

#[cfg(test)]
mod tests;
