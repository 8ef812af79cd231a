//! The first samples of every sampler at a fixed seed, to four decimals: a change of any
//! sampler, of the stream or of the roles of ξ1 and ξ2 shows up here.

use std::fmt::Write;

use ch02_sampling::ShapeName;
use ch02_sampling::demo::DemoShapes;
use drt_common::rng::{UnitInterval, stream_rng};

#[test]
fn first_samples_of_every_sampler() {
    let shapes = DemoShapes::new();
    let mut text = String::new();
    for shape in ShapeName::ALL {
        let mut rng = stream_rng(7, &[]);
        let _ = writeln!(text, "{shape}:");
        for _ in 0..8 {
            let u = rng.unit_pair();
            let p = shapes.sample(shape, u).to_vec3();
            let _ = writeln!(
                text,
                "  ({:.4}, {:.4}) -> ({:.4}, {:.4}, {:.4})",
                u.x, u.y, p.x, p.y, p.z
            );
        }
    }
    insta::assert_snapshot!(text);
}
