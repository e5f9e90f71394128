//! `--target METRIC[@AT]=VALUE[±TOL]` and `--weight METRIC[@AT]=W`: what
//! the optimiser aims at. AT is a point of a sweep (`@25mm` of bump travel,
//! or of rack travel for the steer metrics; `@2deg` of body roll) or a range
//! (`@-25:25mm`: the RMS of the residual over [`super::metric::RANGE_POINTS`]
//! evenly spaced points); no AT reads the design position. A target's
//! residual is its value less VALUE (for a range, the RMS of that over the
//! range); it is met when |residual| ≤ TOL (the metric's default when no
//! TOL is given), and it costs W·(residual/TOL)².

use super::metric::{Ask, At, MetricInfo, Sweep, find};

/// One target.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// The text as given (`toe_deg@-25:25mm=0±0.02`).
    pub text: String,
    /// The metric and where it is read.
    pub ask: Ask,
    /// The value aimed at, in the metric's unit.
    pub value: f64,
    /// The tolerance, in the metric's unit.
    pub tolerance: f64,
    /// The weight (1 unless `--weight` says otherwise).
    pub weight: f64,
}

impl Target {
    /// The left-hand side as written: `METRIC` or `METRIC@AT`.
    pub fn name(&self) -> &str {
        self.text
            .split_once('=')
            .map_or(&self.text, |(l, _)| l.trim())
    }
}

fn finite(s: &str) -> Option<f64> {
    s.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Parses `@AT` (without the `@`) for `metric`.
fn parse_at(metric: &MetricInfo, text: &str) -> Result<At, String> {
    let t = text.trim();
    let (number, sweep, scale) = if let Some(n) = t.strip_suffix("mm") {
        let sweep = if metric.steer {
            Sweep::Steer
        } else {
            Sweep::Bump
        };
        (n, sweep, 1e-3)
    } else if let Some(n) = t.strip_suffix("deg").or_else(|| t.strip_suffix('°')) {
        (n, Sweep::Roll, 1f64.to_radians())
    } else {
        return Err(format!(
            "`@{t}`: give the place with its unit, `@25mm` (bump or rack travel), `@-25:25mm` (a range) or `@2deg` (body roll)"
        ));
    };
    if !metric.along(sweep) {
        return Err(format!(
            "`{}` cannot be read at {} (`@{t}`); it is read {}",
            metric.name,
            sweep.noun(),
            metric.places()
        ));
    }
    let limit = match sweep {
        Sweep::Roll => 20.0,
        Sweep::Bump => 500.0,
        Sweep::Steer => 300.0,
    };
    let within = |v: f64| v.abs() <= limit;
    let bad_number = |n: &str| {
        format!(
            "`{n}` in `@{t}` is not a number within ±{limit} {}",
            sweep.unit()
        )
    };
    let at = match number.split_once(':') {
        Some((a, b)) => {
            let (a, b) = (
                finite(a)
                    .filter(|v| within(*v))
                    .ok_or_else(|| bad_number(a))?,
                finite(b)
                    .filter(|v| within(*v))
                    .ok_or_else(|| bad_number(b))?,
            );
            if a >= b {
                return Err(format!(
                    "`@{t}`: a range runs from the smaller to the larger value, got {a} ≥ {b}"
                ));
            }
            At::Range(sweep, a * scale, b * scale)
        }
        None => {
            let v = finite(number)
                .filter(|v| within(*v))
                .ok_or_else(|| bad_number(number))?;
            At::Point(sweep, v * scale)
        }
    };
    if metric.name == "ackermann_percent" {
        let zero = match at {
            At::Point(_, v) => v == 0.0,
            At::Range(_, a, b) => a <= 0.0 && b >= 0.0,
            At::Design => true,
        };
        if zero {
            return Err(format!(
                "`@{t}`: Ackermann is undefined with the wheels straight (zero rack travel); read it on one side, e.g. @30mm or @10:40mm"
            ));
        }
    }
    Ok(at)
}

/// Parses `METRIC[@AT]` into what it asks.
pub fn parse_ask(text: &str) -> Result<Ask, String> {
    let (name, at) = match text.split_once('@') {
        Some((n, a)) => (n.trim(), Some(a)),
        None => (text.trim(), None),
    };
    let metric = find(name).ok_or_else(|| {
        let names: Vec<&str> = super::metric::METRICS.iter().map(|m| m.name).collect();
        let hint = crate::scene::suggest::nearest(name, names.iter().copied())
            .map(|n| format!("did you mean `{n}`? "))
            .unwrap_or_default();
        format!(
            "unknown metric `{name}`: {hint}the metrics are {} (wishbone optimize --help)",
            names.join(", ")
        )
    })?;
    let at = match at {
        Some(a) => parse_at(metric, a)?,
        None if metric.design => At::Design,
        None => {
            return Err(format!(
                "`{name}` has no design value; it is read {}",
                metric.places()
            ));
        }
    };
    Ok(Ask { metric, at })
}

/// Parses `METRIC[@AT]=VALUE[±TOL]` (`+-` for `±`).
pub fn parse_target(text: &str) -> Result<Target, String> {
    let bad = |problem: String| format!("--target `{text}`: {problem}");
    let (lhs, rhs) = text
        .split_once('=')
        .ok_or_else(|| bad("expected METRIC[@AT]=VALUE[±TOL]".into()))?;
    let ask = parse_ask(lhs).map_err(bad)?;
    let (value, tolerance) = match rhs.split_once('±').or_else(|| rhs.split_once("+-")) {
        Some((v, t)) => (v, Some(t)),
        None => (rhs, None),
    };
    let value = finite(value)
        .ok_or_else(|| bad(format!("VALUE `{}` is not a finite number", value.trim())))?;
    let tolerance = match tolerance {
        Some(t) => finite(t).filter(|t| *t > 0.0).ok_or_else(|| {
            bad(format!(
                "TOL `{}` must be a number > 0 (in {})",
                t.trim(),
                ask.metric.unit
            ))
        })?,
        None => ask.metric.tolerance,
    };
    Ok(Target {
        text: text.trim().to_string(),
        ask,
        value,
        tolerance,
        weight: 1.0,
    })
}

/// Applies `--weight METRIC[@AT]=W` to the targets it names: with AT the
/// target read there, without it every target of the metric.
pub fn apply_weight(targets: &mut [Target], text: &str) -> Result<(), String> {
    let bad = |problem: String| format!("--weight `{text}`: {problem}");
    let (lhs, w) = text
        .split_once('=')
        .ok_or_else(|| bad("expected METRIC[@AT]=W".into()))?;
    let w = finite(w)
        .filter(|w| *w > 0.0)
        .ok_or_else(|| bad(format!("W `{}` must be a number > 0", w.trim())))?;
    let whole_metric = !lhs.contains('@');
    let ask = if whole_metric {
        None
    } else {
        Some(parse_ask(lhs).map_err(bad)?)
    };
    let name = lhs.split('@').next().unwrap_or("").trim();
    let mut hit = false;
    for t in targets.iter_mut() {
        let matches = match &ask {
            Some(a) => t.ask == *a,
            None => t.ask.metric.name == name,
        };
        if matches {
            t.weight = w;
            hit = true;
        }
    }
    if !hit {
        if whole_metric {
            parse_ask(lhs).map_err(bad)?;
        }
        return Err(bad(format!("no --target reads `{}`", lhs.trim())));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_targets_at_design_at_points_and_over_ranges() {
        let t = parse_target("camber_gain_deg_per_m=-20±0.5").unwrap();
        assert_eq!((t.value, t.tolerance, t.ask.at), (-20.0, 0.5, At::Design));
        let t = parse_target("toe_deg@25mm=0.1").unwrap();
        assert_eq!(t.ask.at, At::Point(Sweep::Bump, 0.025));
        assert_eq!(t.tolerance, 0.01);
        assert_eq!(t.name(), "toe_deg@25mm");
        let t = parse_target("toe_deg@-25:25mm=0+-0.02").unwrap();
        assert_eq!(t.ask.at, At::Range(Sweep::Bump, -0.025, 0.025));
        assert_eq!(t.tolerance, 0.02);
        let t = parse_target("camber_deg@2deg=-1.5").unwrap();
        assert_eq!(t.ask.at, At::Point(Sweep::Roll, 2f64.to_radians()));
        let t = parse_target("ackermann_percent@30mm=50").unwrap();
        assert_eq!(t.ask.at, At::Point(Sweep::Steer, 0.03));
    }

    #[test]
    fn refuses_bad_targets_naming_the_argument_and_the_problem() {
        for (text, needle) in [
            (
                "camber_gian_deg_per_m=1",
                "did you mean `camber_gain_deg_per_m`",
            ),
            ("camber_gain_deg_per_m", "METRIC[@AT]=VALUE"),
            ("camber_gain_deg_per_m=x", "VALUE `x`"),
            ("camber_gain_deg_per_m=1±0", "TOL `0`"),
            ("camber_gain_deg_per_m=1±-1", "TOL `-1`"),
            (
                "camber_gain_deg_per_m@25mm=1",
                "cannot be read at bump travel",
            ),
            ("toe_deg@25=0", "with its unit"),
            ("toe_deg@25:-25mm=0", "smaller to the larger"),
            ("toe_deg@900mm=0", "within ±500"),
            ("half_track_change_m=0", "no design value"),
            (
                "ackermann_percent@-30:30mm=50",
                "undefined with the wheels straight",
            ),
            ("caster_deg@2deg=4", "cannot be read at body roll"),
        ] {
            let e = parse_target(text).unwrap_err();
            assert!(e.contains(needle) && e.contains(text), "{text}: {e}");
        }
    }

    #[test]
    fn weights_go_to_the_targets_they_name() {
        let mut t = vec![
            parse_target("toe_deg@25mm=0").unwrap(),
            parse_target("toe_deg@-25mm=0").unwrap(),
            parse_target("camber_deg=0").unwrap(),
        ];
        apply_weight(&mut t, "toe_deg@25mm=4").unwrap();
        assert_eq!([t[0].weight, t[1].weight, t[2].weight], [4.0, 1.0, 1.0]);
        apply_weight(&mut t, "toe_deg=2").unwrap();
        assert_eq!([t[0].weight, t[1].weight, t[2].weight], [2.0, 2.0, 1.0]);
        assert!(
            apply_weight(&mut t, "caster_deg=2")
                .unwrap_err()
                .contains("no --target")
        );
        assert!(
            apply_weight(&mut t, "toe_deg=0")
                .unwrap_err()
                .contains("> 0")
        );
        assert!(
            apply_weight(&mut t, "tow_deg=1")
                .unwrap_err()
                .contains("unknown metric")
        );
    }
}
