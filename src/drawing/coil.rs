//! The coil spring drawn between its seats, for the viewer and the CPU
//! drawings alike: a helix about the seat-to-seat axis whose end points are
//! the seats whatever their distance and direction.

use super::parts::P3;
use std::f64::consts::TAU;

/// `a + t (b − a)`.
fn lerp3(a: P3, b: P3, t: f64) -> P3 {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

/// A coil spring from the seat `bottom` to the seat `top`: the polyline
/// starts at `bottom`, runs `turns` coils of `radius_m` about the axis and
/// ends at `top`, so its end points sit on the seats whatever their distance.
pub fn helix(bottom: P3, top: P3, radius_m: f64, turns: f64, samples_per_turn: usize) -> Vec<P3> {
    let axis = [top[0] - bottom[0], top[1] - bottom[1], top[2] - bottom[2]];
    let (e1, e2) = perpendicular_basis(axis);
    let n = ((turns * samples_per_turn as f64).ceil() as usize).max(2);
    let mut out = Vec::with_capacity(n + 3);
    out.push(bottom);
    for k in 0..=n {
        let t = k as f64 / n as f64;
        let (s, c) = (TAU * turns * t).sin_cos();
        let on_axis = lerp3(bottom, top, t);
        out.push([0, 1, 2].map(|i| on_axis[i] + radius_m * (c * e1[i] + s * e2[i])));
    }
    out.push(top);
    out
}

/// Two unit vectors perpendicular to `axis` and to each other.
fn perpendicular_basis(axis: P3) -> (P3, P3) {
    let len = norm(axis).max(f64::MIN_POSITIVE);
    let a = axis.map(|v| v / len);
    let helper = if a[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = normalise(cross(a, helper));
    (e1, cross(a, e1))
}

fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: P3) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn normalise(a: P3) -> P3 {
    let n = norm(a);
    a.map(|v| v / n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spring_ends_sit_on_the_seats_at_every_frame() {
        let top = [0.0, 0.5, 0.76];
        for frame in 0..50 {
            let bottom = [0.0, 0.5, 0.39 + 0.05 * (frame as f64 * 0.3).sin()];
            let h = helix(bottom, top, 0.05, 6.25, 24);
            assert_eq!(h[0], bottom);
            assert_eq!(*h.last().unwrap(), top);
            for p in &h {
                assert!(p[2] >= bottom[2] - 1e-12 && p[2] <= top[2] + 1e-12);
                let r = ((p[0]).powi(2) + (p[1] - 0.5).powi(2)).sqrt();
                assert!(r <= 0.05 + 1e-12);
            }
        }
    }
}
