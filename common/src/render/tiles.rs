//! The image cut into tiles: the render loop's unit of parallel work.

use glam::UVec2;

use super::PixelRect;

/// The tiles of `rect`, each `tile_size` × `tile_size` pixels (narrower along the right edge and
/// shorter along the bottom when `tile_size` does not divide the rectangle), in row-major order:
/// left to right, then top to bottom, starting at `rect.min`.
///
/// The tiles cover `rect` exactly once; an empty `rect` has no tiles.
///
/// # Panics
/// When `tile_size` is 0 (the render loop refuses such settings before it gets here).
#[must_use]
pub fn tiles(rect: PixelRect, tile_size: u32) -> Vec<PixelRect> {
    assert!(tile_size > 0, "a tile must be at least one pixel wide");
    let size = rect.size();
    let columns = size.x.div_ceil(tile_size);
    let rows = size.y.div_ceil(tile_size);
    (0..rows)
        .flat_map(|row| {
            (0..columns).map(move |column| {
                let min = rect.min + UVec2::new(column, row) * tile_size;
                let max = min.saturating_add(UVec2::splat(tile_size)).min(rect.max);
                PixelRect { min, max }
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(min: (u32, u32), max: (u32, u32)) -> PixelRect {
        PixelRect {
            min: UVec2::new(min.0, min.1),
            max: UVec2::new(max.0, max.1),
        }
    }

    #[test]
    fn tiles_cover_a_ragged_rectangle_exactly_once() {
        let whole = rect((3, 2), (40, 25));
        let mut hits = vec![0u32; 40 * 25];
        for tile in tiles(whole, 8) {
            assert!(tile.area() > 0, "empty tile {tile:?}");
            for y in tile.min.y..tile.max.y {
                for x in tile.min.x..tile.max.x {
                    hits[(y * 40 + x) as usize] += 1;
                }
            }
        }
        for y in 0..25 {
            for x in 0..40 {
                let expected = u32::from(whole.contains(UVec2::new(x, y)));
                assert_eq!(hits[(y * 40 + x) as usize], expected, "pixel ({x}, {y})");
            }
        }
    }

    #[test]
    fn tiles_run_row_major_with_short_edge_tiles() {
        let got = tiles(rect((0, 0), (5, 3)), 2);
        let want = [
            rect((0, 0), (2, 2)),
            rect((2, 0), (4, 2)),
            rect((4, 0), (5, 2)),
            rect((0, 2), (2, 3)),
            rect((2, 2), (4, 3)),
            rect((4, 2), (5, 3)),
        ];
        assert_eq!(got, want);
    }

    #[test]
    fn a_tile_larger_than_the_image_is_the_image() {
        let whole = rect((0, 0), (7, 5));
        assert_eq!(tiles(whole, 64), [whole]);
        assert_eq!(tiles(whole, u32::MAX), [whole]);
    }

    #[test]
    fn an_empty_rectangle_has_no_tiles() {
        assert!(tiles(rect((4, 4), (4, 9)), 2).is_empty());
    }
}
