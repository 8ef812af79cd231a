//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.
//!
//! Both target [`MovingPrimitive::at`] where the visible tests do not look: a shape behind an
//! instant's shutter (scene files never build one: with `t0 = t1` a moving shape becomes a static
//! one at its first keyframe), and the keyframe's bits wherever the shutter's fraction is 0, not
//! only at `t0` itself.

use ch05_motion_blur::moving::MovingPrimitive;
use ch05_motion_blur::shutter::Shutter;
use drt_common::shapes::{Parallelogram, Primitive, Sphere};
use glam::Vec3;

/// A sphere and a parallelogram whose keyframes have −0 coordinates, which adding a zero offset
/// would turn into +0.
fn keyframes() -> [Primitive; 2] {
    let sphere = Sphere::new(Vec3::new(-0.0, 1.0, -0.0), 0.5).expect("a sphere");
    let quad = Parallelogram::new(
        Vec3::new(-0.0, -0.0, 2.0),
        Vec3::new(1.0, -0.0, 2.0),
        Vec3::new(-0.0, 1.0, 2.0),
    )
    .expect("a parallelogram");
    [Primitive::Sphere(sphere), Primitive::Parallelogram(quad)]
}

/// Targets `MovingPrimitive::at`. Plausible wrong solution: the shutter's fraction re-derived as
/// `((t − t0)/(t1 − t0)).clamp(0, 1)` instead of taken from `Shutter::fraction`, which knows
/// that an instant's shutter is always at 0. With `t0 = t1` that is 0/0 = NaN at the instant
/// (`clamp` keeps the NaN: the shape's coordinates become NaN and it vanishes) and +∞ → 1 after
/// it (the shape jumps to its second keyframe). Exact: the keyframe itself at every time.
#[test]
fn a_shape_behind_an_instant_shutter_stays_at_its_first_keyframe_at_every_time() {
    let instant = Shutter::instant(1.0).expect("an instant");
    for start in keyframes() {
        let moving = MovingPrimitive::new(start, Vec3::new(4.0, -2.0, 3.0), instant);
        for time in [1.0, 0.25, 5.0, -3.0] {
            let at = moving.at(time);
            assert_eq!(
                at, start,
                "a shape moving by (4, −2, 3) behind an instant shutter at 1, at time {time}: \
                 expected its keyframe {start:?} exactly (tolerance 0), got {at:?}"
            );
        }
    }
}

/// Targets `MovingPrimitive::at`. Plausible wrong solution: the keyframe returned on a test of
/// the time (`t == t0`, or `t <= t0`) instead of the fraction (`s == 0`), and the zero offset
/// `0·Δ` added everywhere else the fraction is 0: before the shutter opens (for `t == t0`) and at
/// every time of an instant's shutter (for both). Adding +0 turns a −0 coordinate into +0, so
/// the shape is no longer its keyframe bit for bit, which the region's own comment asks for at
/// λ = 0. Exact: the `Debug` text, which shows the sign of a zero.
#[test]
fn wherever_the_fraction_is_zero_the_shape_is_its_keyframe_bit_for_bit() {
    let open = Shutter::new(0.5, 2.5).expect("a shutter");
    let instant = Shutter::instant(1.0).expect("an instant");
    let cases = [
        (open, "[0.5, 2.5]", [0.5, 0.0, -7.0]),
        (instant, "the instant 1", [1.0, 0.0, 5.0]),
    ];
    for start in keyframes() {
        for (shutter, name, times) in cases {
            let moving = MovingPrimitive::new(start, Vec3::new(4.0, 0.0, 0.0), shutter);
            for time in times {
                assert_eq!(
                    shutter.fraction(time),
                    0.0,
                    "the fraction of the shutter {name} at time {time}"
                );
                let (got, expected) = (format!("{:?}", moving.at(time)), format!("{start:?}"));
                assert_eq!(
                    got, expected,
                    "a shape moving by (4, 0, 0) over the shutter {name}, at time {time} \
                     (fraction 0): expected its keyframe bit for bit (tolerance 0, −0 stays −0), \
                     got the left against the keyframe on the right"
                );
            }
        }
    }
}
