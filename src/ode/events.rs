//! Events: roots of user functions `g(t, y)` located on the dense output.
//!
//! A root is a sign change of `g` inside a step, over the half-open interval
//! `(t_a, t_b]`. Each step is cut into [`Options::event_samples`](super::Options::event_samples)
//! subintervals, so that two roots inside one step (where `g` has the same
//! sign at both ends) are both found; each bracket is then narrowed on the
//! interpolant to a few ulp in `t` by the Illinois variant of regula falsi
//! with a bisection safeguard. A value exactly 0 at a sample point is a root
//! there, reported once: the next interval, which starts at that zero, cannot
//! report it again. The crate's own events that vary monotonically with one
//! state component (a ship's zig-zag reversal, a gear's arrival at a held
//! command) skip the interior samples of a step on which that component is
//! shown monotone and their value keeps its sign: they cannot cross there.

use nalgebra::SVector;

use super::solution::{EventRecord, Segment};

/// Which sign changes of an event function count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Direction {
    /// From negative to positive only (`direction = +1` in scipy).
    Rising,
    /// From positive to negative only (`direction = -1`).
    Falling,
    /// Both (`direction = 0`, the default).
    #[default]
    Either,
}

/// A boxed event function `g(t, y)`.
pub type EventFn<'e, const N: usize> = Box<dyn Fn(f64, &SVector<f64, N>) -> f64 + 'e>;

/// An event: a function `g(t, y)` whose roots are located and recorded, and
/// may stop the run.
pub struct Event<'e, const N: usize> {
    function: EventFn<'e, N>,
    direction: Direction,
    terminal: Option<usize>,
    /// The state component through which alone `g` varies, monotonically
    /// (see [`Event::monotone_in`]).
    monotone_in: Option<usize>,
}

impl<const N: usize> std::fmt::Debug for Event<'_, N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Event")
            .field("direction", &self.direction)
            .field("terminal", &self.terminal)
            .field("monotone_in", &self.monotone_in)
            .finish_non_exhaustive()
    }
}

impl<'e, const N: usize> Event<'e, N> {
    /// A non-terminal event counting both directions.
    pub fn new(function: impl Fn(f64, &SVector<f64, N>) -> f64 + 'e) -> Self {
        Self {
            function: Box::new(function),
            direction: Direction::Either,
            terminal: None,
            monotone_in: None,
        }
    }

    /// Count only sign changes in `direction`.
    #[must_use]
    pub fn direction(mut self, direction: Direction) -> Self {
        self.direction = direction;
        self
    }

    /// Stop the run at the `count`-th occurrence (`count >= 1`; 0 means never).
    #[must_use]
    pub fn terminal(mut self, count: usize) -> Self {
        self.terminal = (count > 0).then_some(count);
        self
    }

    /// Declares that `g` depends on `(t, y)` through `y[component]` alone,
    /// monotonically (`sign psi - b` of a zig-zag's heading, the gap
    /// `c* - x` of a gear toward a held command). On a step over which the
    /// interpolant of that component is shown monotone
    /// ([`Segment::is_monotone`]) `g` then changes sign at most once, and
    /// where its ends have one sign (or it moves off a zero) the step has
    /// no root: its [`event_samples`](super::Options::event_samples)
    /// interior points are not read. Any other step is scanned at its
    /// samples as an undeclared event's is, so a root is located from the
    /// same bracket, to the same bits.
    #[must_use]
    pub(crate) fn monotone_in(mut self, component: usize) -> Self {
        self.monotone_in = Some(component);
        self
    }

    /// The component `g` is declared monotone in, if any
    /// ([`monotone_in`](Self::monotone_in)).
    #[cfg(test)]
    pub(crate) fn declared_monotone_in(&self) -> Option<usize> {
        self.monotone_in
    }

    /// The number of occurrences that stops the run, if it is terminal.
    #[must_use]
    pub fn terminal_count(&self) -> Option<usize> {
        self.terminal
    }

    /// The same function and direction, borrowed, stopping the run at the
    /// `count`-th occurrence (`None`: never): how a run made of several
    /// integrations carries a user's events across them.
    pub(crate) fn borrowed(&self, count: Option<usize>) -> Event<'_, N> {
        Event {
            function: Box::new(move |t, y| (self.function)(t, y)),
            direction: self.direction,
            terminal: count,
            monotone_in: self.monotone_in,
        }
    }

    /// The value `g(t, y)`.
    pub fn value(&self, t: f64, y: &SVector<f64, N>) -> f64 {
        (self.function)(t, y)
    }
}

/// A root found in one step.
#[derive(Debug, Clone, Copy)]
struct Root {
    t: f64,
    event: usize,
}

/// What a scan of one step concluded.
pub(crate) enum Scan<const N: usize> {
    Continue,
    /// A terminal event fired at `(t, y)`.
    Terminal(f64, SVector<f64, N>),
    /// An event function returned a non-finite value: the message says where.
    Failed(String),
}

/// The running state of the event functions over a run (which owns them:
/// a run of a batch's lane keeps its events beside its state).
pub(crate) struct Tracker<'e, const N: usize> {
    events: Vec<Event<'e, N>>,
    /// Last sampled value and its sign (-1, 0, +1) per event.
    last: Vec<(f64, i8)>,
    counts: Vec<usize>,
    pub records: Vec<EventRecord<N>>,
    roots: Vec<Root>,
    /// The interior sample points as fractions `j / samples` of a step,
    /// `j = 1 .. samples - 1` (computed once: no division per sample).
    fractions: Vec<f64>,
    direction: f64,
}

fn sign(g: f64) -> i8 {
    if g > 0.0 {
        1
    } else if g < 0.0 {
        -1
    } else {
        0
    }
}

fn failed(i: usize, t: f64, g: f64) -> String {
    format!("event function {i} returned {g} at t = {t}")
}

impl<'e, const N: usize> Tracker<'e, N> {
    pub fn new(
        events: Vec<Event<'e, N>>,
        t0: f64,
        y0: &SVector<f64, N>,
        samples: usize,
        direction: f64,
    ) -> Result<Self, String> {
        let mut last = Vec::with_capacity(events.len());
        for (i, e) in events.iter().enumerate() {
            let g = e.value(t0, y0);
            if !g.is_finite() {
                return Err(failed(i, t0, g));
            }
            last.push((g, sign(g)));
        }
        let n = events.len();
        Ok(Self {
            events,
            last,
            counts: vec![0; n],
            records: vec![EventRecord::default(); n],
            roots: Vec::new(),
            fractions: (1..samples).map(|j| j as f64 / samples as f64).collect(),
            direction,
        })
    }

    pub fn is_empty(&self) -> bool {
        self.events.is_empty()
    }

    /// Scans one accepted step for roots and records them in time order.
    pub fn scan(&mut self, seg: &Segment<N>, y_new: &SVector<f64, N>) -> Scan<N> {
        if self.events.is_empty() {
            return Scan::Continue;
        }
        let (t_old, t_new) = (seg.t_old(), seg.t_new());
        self.roots.clear();
        for (i, ev) in self.events.iter().enumerate() {
            let (mut ta, (mut ga, mut sa)) = (t_old, self.last[i]);
            // The value at the step's end, where it was read already.
            let mut g_new = None;
            if let Some(k) = ev.monotone_in {
                // Shown monotone over the step, a function that keeps its
                // sign (or moves off a zero) has no root in it: its
                // interior is not sampled.
                let gb = ev.value(t_new, y_new);
                if !gb.is_finite() {
                    return Scan::Failed(failed(i, t_new, gb));
                }
                let sb = sign(gb);
                if (sa == 0 || sb == sa) && seg.is_monotone(k) {
                    self.last[i] = (gb, sb);
                    continue;
                }
                g_new = Some(gb);
            }
            for j in 0..=self.fractions.len() {
                let (tb, gb) = match self.fractions.get(j) {
                    None => (t_new, g_new.unwrap_or_else(|| ev.value(t_new, y_new))),
                    Some(f) => {
                        let tb = t_old + (t_new - t_old) * f;
                        (tb, ev.value(tb, &seg.eval(tb)))
                    }
                };
                if !gb.is_finite() {
                    return Scan::Failed(failed(i, tb, gb));
                }
                let sb = sign(gb);
                if sa != 0 && sb != sa {
                    let rising = sa < 0;
                    let wanted = match ev.direction {
                        Direction::Either => true,
                        Direction::Rising => rising,
                        Direction::Falling => !rising,
                    };
                    if wanted {
                        let t = if sb == 0 {
                            tb
                        } else {
                            find_root(|t| ev.value(t, &seg.eval(t)), ta, ga, tb, gb)
                        };
                        self.roots.push(Root { t, event: i });
                    }
                }
                (ta, ga, sa) = (tb, gb, sb);
            }
            self.last[i] = (ga, sa);
        }
        in_run_order(&mut self.roots, self.direction);
        for k in 0..self.roots.len() {
            let Root { t, event } = self.roots[k];
            let y = if t == t_new { *y_new } else { seg.eval(t) };
            self.records[event].t.push(t);
            self.records[event].y.push(y);
            self.counts[event] += 1;
            if self.events[event].terminal == Some(self.counts[event]) {
                return Scan::Terminal(t, y);
            }
        }
        Scan::Continue
    }
}

/// Sorts a step's roots in the order the run meets them: by `t d` for the
/// run's direction `d = +-1` (a stable sort: the first event first among
/// equal times).
fn in_run_order(roots: &mut [Root], d: f64) {
    roots.sort_by(|a, b| (a.t * d).partial_cmp(&(b.t * d)).expect("roots are finite"));
}

/// The width of the bracket `[a, b]` (either way round).
fn width(a: f64, b: f64) -> f64 {
    (b - a).abs()
}

/// Whether a bracket now `w` wide is at most half as wide as `before`.
fn halved(w: f64, before: f64) -> bool {
    w <= 0.5 * before
}

/// Whether two non-zero values have the same sign.
fn same_sign(x: f64, y: f64) -> bool {
    x.is_sign_negative() == y.is_sign_negative()
}

/// A root of `f` between `a` and `b`, where `fa` and `fb` are non-zero and of
/// opposite signs, narrowed until the bracket is 4 ulp wide: Illinois
/// regula falsi, with a bisection whenever two steps have not halved the
/// bracket (after one step it would bisect most of the time: regula falsi
/// moves one end at a time).
pub(crate) fn find_root(f: impl Fn(f64) -> f64, a: f64, fa: f64, b: f64, fb: f64) -> f64 {
    let (mut a, mut fa, mut b, mut fb) = (a, fa, b, fb);
    let mut side = 0i8;
    // The bracket's width at the start of the last step and of this one.
    let mut width_before = width(a, b);
    let mut width_now = width_before;
    for _ in 0..200 {
        let tol = 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
        if width(a, b) <= tol {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        let (lo, hi) = (a.min(b), a.max(b));
        if !(c > lo && c < hi) {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if !fc.is_finite() {
            // Nothing better to go on: keep the bracket's midpoint.
            return 0.5 * (a + b);
        }
        if same_sign(fc, fb) {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        if !halved(width(a, b), width_before) {
            // Slow progress (two steps have not halved the bracket): bisect
            // once.
            let m = 0.5 * (a + b);
            let fm = f(m);
            if fm == 0.0 || !fm.is_finite() {
                return m;
            }
            if same_sign(fm, fb) {
                b = m;
                fb = fm;
            } else {
                a = m;
                fa = fm;
            }
            side = 0;
        }
        (width_before, width_now) = (width_now, width(a, b));
    }
    nearer_zero(a, fa, b, fb)
}

/// Of two ends `a` and `b` with values `fa` and `fb`, the one whose value is
/// nearer 0 (`b` on a tie).
fn nearer_zero(a: f64, fa: f64, b: f64, fb: f64) -> f64 {
    if fa.abs() < fb.abs() {
        a
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_of_cosine_to_a_few_ulp() {
        let r = find_root(f64::cos, 1.0, 1.0f64.cos(), 2.0, 2.0f64.cos());
        assert!((r - std::f64::consts::FRAC_PI_2).abs() <= 4.0 * f64::EPSILON * 2.0);
        // Backward bracket.
        let r = find_root(f64::cos, 2.0, 2.0f64.cos(), 1.0, 1.0f64.cos());
        assert!((r - std::f64::consts::FRAC_PI_2).abs() <= 8.0 * f64::EPSILON);
        // A function regula falsi alone converges slowly on.
        let f = |x: f64| x.powi(9) - 1e-9;
        let r = find_root(f, 0.0, f(0.0), 1.0, f(1.0));
        assert!((r - 0.1).abs() <= 1e-15, "{r}");
    }

    /// The root `find_root` gives on `[a, b]` and how many times it
    /// evaluated `f`.
    fn counted(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> (f64, usize) {
        let n = std::cell::Cell::new(0usize);
        let r = find_root(
            |x| {
                n.set(n.get() + 1);
                f(x)
            },
            a,
            f(a),
            b,
            f(b),
        );
        (r, n.get())
    }

    /// Regula falsi is exact on a straight line: one evaluation, either
    /// way round, also far from 0. On smooth roots Illinois converges
    /// superlinearly, in far fewer evaluations than the bisection of a
    /// bracket of width 1 or 10 to 4 ulp (about 50): cos on [1, 2] and
    /// `x^2 = 1/2` on [0, 1] in at most 10, `e^x = 2` on [0, 10] in at most
    /// 30, and `x^9 = 1e-9`, on which regula falsi alone crawls, in fewer
    /// than 40.
    #[test]
    fn illinois_takes_few_evaluations() {
        assert_eq!(counted(&|x| x - 0.3, 0.0, 1.0), (0.3, 1));
        assert_eq!(counted(&|x| x - 0.3, 1.0, 0.0), (0.3, 1));
        assert_eq!(counted(&|x| x - 1000.3, 1000.0, 1001.0), (1000.3, 1));
        for (a, b) in [(1.0, 2.0), (2.0, 1.0)] {
            let (r, evaluations) = counted(&f64::cos, a, b);
            assert!((r - std::f64::consts::FRAC_PI_2).abs() <= 8.0 * f64::EPSILON);
            assert!(evaluations <= 8, "{evaluations}");
        }
        // Far from 0 the bracket's 4 ulp are relative: cos(x) = 0 at
        // 318.5 pi on [1000, 1001] (ulp 1.1e-13).
        let (r, evaluations) = counted(&f64::cos, 1000.0, 1001.0);
        assert!((r - 318.5 * std::f64::consts::PI).abs() <= 1e-12, "{r}");
        assert!(evaluations <= 8, "{evaluations}");
        let (r, evaluations) = counted(&|x: f64| x * x - 0.5, 0.0, 1.0);
        assert!((r - std::f64::consts::FRAC_1_SQRT_2).abs() <= 4.0 * f64::EPSILON);
        assert!(evaluations <= 10, "{evaluations}");
        let (r, evaluations) = counted(&|x: f64| x.exp() - 2.0, 0.0, 10.0);
        assert!(
            (r - std::f64::consts::LN_2).abs() <= 4.0 * f64::EPSILON,
            "{r}"
        );
        assert!(evaluations <= 30, "{evaluations}");
        let (r, evaluations) = counted(&|x: f64| x.powi(9) - 1e-9, 0.0, 1.0);
        assert!(
            (r - 0.1).abs() <= 1e-15 && evaluations < 40,
            "{r} {evaluations}"
        );
    }

    /// A bracket that fails to halve is bisected at once: on `(x - 1)^9 =
    /// 1e-9` over [1, 2] the chord's root is `1 + 1e-9` (by hand: `fa =
    /// -1e-9`, `fb = 1 - 1e-9`), which moves the bracket's low end by
    /// 1e-9 only, so the next point evaluated is the new bracket's midpoint.
    #[test]
    fn a_bracket_that_fails_to_halve_is_bisected() {
        let points = std::cell::RefCell::new(Vec::new());
        let f = |x: f64| (x - 1.0).powi(9) - 1e-9;
        find_root(
            |x| {
                points.borrow_mut().push(x);
                f(x)
            },
            1.0,
            f(1.0),
            2.0,
            f(2.0),
        );
        let p = points.into_inner();
        assert!((p[0] - (1.0 + 1e-9)).abs() < 1e-15, "{p:?}");
        assert_eq!(p[1], 0.5 * (p[0] + 2.0), "{p:?}");
        // A non-finite value at that midpoint ends the search there.
        let g = |x: f64| {
            if (1.4..1.6).contains(&x) {
                f64::NAN
            } else {
                f(x)
            }
        };
        assert_eq!(find_root(g, 1.0, g(1.0), 2.0, g(2.0)), p[1]);
    }

    /// `y(t) = t` over one step from `t_old` to `t_old + h`: a cubic
    /// Hermite segment of a line is that line.
    fn line(t_old: f64, h: f64) -> Segment<1> {
        let v = |x: f64| SVector::<f64, 1>::new(x);
        Segment::Hermite {
            t_old,
            h,
            ends: [v(t_old), v(t_old + h), v(1.0), v(1.0)],
        }
    }

    #[test]
    fn an_event_shows_its_settings_and_a_count_of_0_never_stops() {
        let e = Event::<1>::new(|t, _| t)
            .direction(Direction::Rising)
            .terminal(2);
        assert_eq!(
            format!("{e:?}"),
            "Event { direction: Rising, terminal: Some(2), monotone_in: None, .. }"
        );
        assert_eq!(e.terminal_count(), Some(2));
        assert_eq!(
            Event::<1>::new(|t, _| t).terminal(1).terminal_count(),
            Some(1)
        );
        assert_eq!(Event::<1>::new(|t, _| t).terminal(0).terminal_count(), None);
    }

    #[test]
    fn the_sign_of_zero_is_zero() {
        assert_eq!(
            [2.0, 1e-300, -1e-300, -3.0, 0.0, -0.0].map(sign),
            [1, 1, -1, -1, 0, 0]
        );
    }

    /// A value exactly 0 at a sample is one root there: `(y - 1/2)^2`
    /// touches 0 at the sample t = 1/2 of a step from 0 to 1 in 4 parts.
    #[test]
    fn a_zero_at_a_sample_is_one_root() {
        let y0 = SVector::<f64, 1>::new(0.0);
        let touch = Event::new(|_t, y: &SVector<f64, 1>| (y[0] - 0.5).powi(2));
        let mut tracker = Tracker::new(vec![touch], 0.0, &y0, 4, 1.0).unwrap();
        let seg = line(0.0, 1.0);
        assert!(matches!(tracker.scan(&seg, &seg.eval(1.0)), Scan::Continue));
        assert_eq!(tracker.records[0].t, vec![0.5]);
    }

    /// An event declared monotone in a component is read at a step's ends
    /// alone where the step's interpolant of that component is monotone
    /// and the ends have one sign, and sampled elsewhere. Over `y = t` from
    /// 0 to 1, `(y - 0.3)(y - 0.6)` (which breaks the declaration: it is
    /// not monotone in `y`) has the same sign at both ends, so its two
    /// roots are found only undeclared; `y - 0.3` changes sign, so the
    /// step is sampled and its root is the undeclared one's, bit for bit.
    /// Over `y = theta - theta^2`, which is not monotone, `y - 0.2`
    /// declared monotone in `y` is sampled, and both its roots `(1 -+ sqrt
    /// 0.2) / 2` are found.
    #[test]
    fn a_monotone_event_is_read_at_the_ends_of_a_monotone_step_alone() {
        let v = |x: f64| SVector::<f64, 1>::new(x);
        let near = |t: &[f64], expected: &[f64]| {
            t.len() == expected.len()
                && t.iter()
                    .zip(expected)
                    .all(|(a, b)| (a - b).abs() <= 4.0 * f64::EPSILON)
        };
        let seg = line(0.0, 1.0);
        let two = || Event::new(|_t, y: &SVector<f64, 1>| (y[0] - 0.3) * (y[0] - 0.6));
        let one = || Event::new(|_t, y: &SVector<f64, 1>| y[0] - 0.3);
        let events = vec![two(), two().monotone_in(0), one(), one().monotone_in(0)];
        let mut tracker = Tracker::new(events, 0.0, &v(0.0), 4, 1.0).unwrap();
        assert!(matches!(tracker.scan(&seg, &seg.eval(1.0)), Scan::Continue));
        let t: Vec<&[f64]> = tracker.records.iter().map(|r| r.t.as_slice()).collect();
        assert!(near(t[0], &[0.3, 0.6]), "{t:?}");
        assert!(t[1].is_empty(), "{t:?}");
        assert!(near(t[2], &[0.3]), "{t:?}");
        assert_eq!(t[3], t[2], "the same bracket, the same bits");
        // A borrowed event keeps its declaration.
        let m = two().monotone_in(0);
        assert_eq!(m.borrowed(None).declared_monotone_in(), Some(0));

        let arch = Segment::Hermite {
            t_old: 0.0,
            h: 1.0,
            ends: [v(0.0), v(0.0), v(1.0), v(-1.0)],
        };
        let low = Event::new(|_t, y: &SVector<f64, 1>| y[0] - 0.2).monotone_in(0);
        let mut tracker = Tracker::new(vec![low], 0.0, &v(0.0), 4, 1.0).unwrap();
        assert!(matches!(tracker.scan(&arch, &v(0.0)), Scan::Continue));
        let r = 0.2f64.sqrt();
        let found = &tracker.records[0].t;
        assert!(
            found.len() == 2
                && (found[0] - (1.0 - r) / 2.0).abs() < 1e-14
                && (found[1] - (1.0 + r) / 2.0).abs() < 1e-14,
            "{found:?}"
        );
    }

    /// Backwards (`y = t` from t = 1 down to 0) the roots of one step come
    /// in the run's order, falling `t`: `(y - 0.6)(y - 0.8)` at 0.8 then
    /// 0.6; of two terminal events, the one the run meets first (at 0.8)
    /// stops it, whatever their order in the list.
    #[test]
    fn roots_come_in_the_runs_order_backwards() {
        let y0 = SVector::<f64, 1>::new(1.0);
        let seg = line(1.0, -1.0);
        let y1 = seg.eval(0.0);
        let near = |t: &[f64], expected: &[f64]| {
            t.len() == expected.len() && t.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-15)
        };
        let two = Event::new(|_t, y: &SVector<f64, 1>| (y[0] - 0.6) * (y[0] - 0.8));
        let mut tracker = Tracker::new(vec![two], 1.0, &y0, 10, -1.0).unwrap();
        assert!(matches!(tracker.scan(&seg, &y1), Scan::Continue));
        assert!(
            near(&tracker.records[0].t, &[0.8, 0.6]),
            "{:?}",
            tracker.records
        );
        let at = |x: f64| Event::new(move |_t, y: &SVector<f64, 1>| y[0] - x).terminal(1);
        let mut tracker = Tracker::new(vec![at(0.6), at(0.8)], 1.0, &y0, 10, -1.0).unwrap();
        match tracker.scan(&seg, &y1) {
            Scan::Terminal(t, y) => assert!(near(&[t, y[0]], &[0.8, 0.8]), "{t} {y}"),
            _ => panic!("no terminal event"),
        }
        assert!(tracker.records[0].t.is_empty(), "{:?}", tracker.records);
    }

    /// An event function that returns a non-finite value is named with the
    /// time, at the start and within a step.
    #[test]
    fn a_non_finite_event_value_is_named() {
        let y0 = SVector::<f64, 1>::new(0.0);
        let fine = || Event::new(|t, _: &SVector<f64, 1>| t - 5.0);
        let bad = Event::new(|_t, _: &SVector<f64, 1>| f64::NAN);
        let err = Tracker::new(vec![fine(), bad], 2.0, &y0, 4, 1.0).err();
        assert_eq!(
            err.as_deref(),
            Some("event function 1 returned NaN at t = 2")
        );
        let late = Event::new(|t, _: &SVector<f64, 1>| if t > 0.6 { f64::INFINITY } else { t });
        let mut tracker = Tracker::new(vec![fine(), late], 0.0, &y0, 4, 1.0).unwrap();
        match tracker.scan(&line(0.0, 1.0), &SVector::<f64, 1>::new(1.0)) {
            Scan::Failed(msg) => assert_eq!(msg, "event function 1 returned inf at t = 0.75"),
            _ => panic!("no failure"),
        }
    }

    /// The search never evaluates `f` at a point it knows already (an end
    /// of the bracket, or a point twice), even where the chord falls on an
    /// end: on a jump from -1e-300 to 1e300 (or the mirror) the chord's
    /// root underflows onto the bracket's end, and the midpoint is taken
    /// instead. The root is the jump, to 4 ulp.
    #[test]
    fn the_search_never_evaluates_a_known_point() {
        for (low, high) in [(-1e-300, 1e300), (-1e300, 1e-300)] {
            let points = std::cell::RefCell::new(vec![0.0, 1.0]);
            let f = |x: f64| if x < 0.3 { low } else { high };
            let r = find_root(
                |x| {
                    points.borrow_mut().push(x);
                    f(x)
                },
                0.0,
                low,
                1.0,
                high,
            );
            let mut p = points.into_inner();
            assert!((r - 0.3).abs() <= 4.0 * f64::EPSILON, "{r}");
            let n = p.len();
            p.sort_by(f64::total_cmp);
            p.dedup();
            assert_eq!(p.len(), n, "a point evaluated twice");
        }
    }

    /// A non-finite value inside the bracket ends the search at the
    /// bracket's midpoint: NaN on (0.5, 1.5) from the first chord's root, 1,
    /// of `x - 1` over [0, 2].
    #[test]
    fn a_non_finite_value_ends_the_search_at_the_midpoint() {
        let f = |x: f64| {
            if x > 0.5 && x < 1.5 {
                f64::NAN
            } else {
                x - 1.0
            }
        };
        assert_eq!(find_root(f, 0.0, -1.0, 2.0, 1.0), 1.0);
        let g = |x: f64| {
            if x > 0.5 && x < 1.5 {
                f64::INFINITY
            } else {
                x - 1.0
            }
        };
        assert_eq!(find_root(g, 2.0, 1.0, 0.0, -1.0), 1.0);
    }

    #[test]
    fn same_sign_of_non_zero_values() {
        assert!(same_sign(1e-300, 2.0) && same_sign(-3.0, -1e-300));
        assert!(!same_sign(-1.0, 1.0) && !same_sign(1.0, -1.0));
    }

    /// The search is the same at any scale: a problem scaled by a power of
    /// 2 (exact in binary) takes the same evaluations to the scaled root.
    #[test]
    fn the_search_is_the_same_at_any_scale() {
        let run = |k: f64| {
            let (r, n) = counted(&|x: f64| (x / k).powi(2) - 0.5, 0.0, k);
            (r / k, n)
        };
        for k in [1.0 / 1024.0, 1024.0, 2f64.powi(40)] {
            assert_eq!(run(k), run(1.0), "k = {k}");
        }
    }

    /// A function and a bracket `[a, b]` of its root.
    type Problem<'a> = (&'a dyn Fn(f64) -> f64, f64, f64);

    /// The search treats its two ends alike: each problem mirrored (`f(-x)`
    /// over `[-b, -a]`, exact in binary) takes the same evaluations to the
    /// mirrored root (to the bracket's 4 ulp: a tie between the last ends'
    /// values goes to `b`).
    #[test]
    fn the_search_treats_both_ends_alike() {
        let problems: [Problem; 5] = [
            (&|x: f64| x * x - 0.5, 0.0, 1.0),
            (&|x: f64| x.exp() - 2.0, 0.0, 10.0),
            (&|x: f64| x.powi(9) - 1e-9, 0.0, 1.0),
            (&|x: f64| (x - 1.0).powi(3) + 0.1, 0.0, 2.0),
            (&f64::cos, 1.0, 2.0),
        ];
        for (f, a, b) in problems {
            let (r, n) = counted(f, a, b);
            let mirrored = |x: f64| f(-x);
            let (r_m, n_m) = counted(&mirrored, -b, -a);
            assert_eq!(n_m, n, "on [{a}, {b}]");
            assert!((r_m + r).abs() <= 4.0 * f64::EPSILON * r.abs(), "{r} {r_m}");
        }
    }

    /// Of the last bracket's ends, the one whose value is nearer 0: below a
    /// jump from -1e-3 to 1, above one from -1 to 1e-3.
    #[test]
    fn the_root_is_the_end_nearer_zero() {
        let r = find_root(|x| if x < 0.3 { -1e-3 } else { 1.0 }, 0.0, -1e-3, 1.0, 1.0);
        assert!(r < 0.3 && r > 0.3 - 1e-15, "{r}");
        let r = find_root(|x| if x < 0.3 { -1.0 } else { 1e-3 }, 0.0, -1.0, 1.0, 1e-3);
        assert!((0.3..0.3 + 1e-15).contains(&r), "{r}");
    }
}
