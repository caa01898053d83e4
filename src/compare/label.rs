//! A tiny 3×5 pixel font to stamp labels ("POV-RAY", "WHITTED", "FLIP 0.0123") on comparison sheets.

use super::image::Image;

/// The glyph rows of `c` (3 bits each, top row first), or `None` for characters the font lacks.
fn glyph(c: char) -> Option<[&'static str; 5]> {
    Some(match c.to_ascii_uppercase() {
        'A' => [".#.", "#.#", "###", "#.#", "#.#"],
        'D' => ["##.", "#.#", "#.#", "#.#", "##."],
        'E' => ["###", "#..", "##.", "#..", "###"],
        'F' => ["###", "#..", "##.", "#..", "#.."],
        'H' => ["#.#", "#.#", "###", "#.#", "#.#"],
        'I' => ["###", ".#.", ".#.", ".#.", "###"],
        'L' => ["#..", "#..", "#..", "#..", "###"],
        'O' => [".#.", "#.#", "#.#", "#.#", ".#."],
        'P' => ["##.", "#.#", "##.", "#..", "#.."],
        'R' => ["##.", "#.#", "##.", "#.#", "#.#"],
        'T' => ["###", ".#.", ".#.", ".#.", ".#."],
        'V' => ["#.#", "#.#", "#.#", "#.#", ".#."],
        'W' => ["#.#", "#.#", "#.#", "###", "#.#"],
        'Y' => ["#.#", "#.#", ".#.", ".#.", ".#."],
        '0' => ["###", "#.#", "#.#", "#.#", "###"],
        '1' => [".#.", "##.", ".#.", ".#.", "###"],
        '2' => ["##.", "..#", ".#.", "#..", "###"],
        '3' => ["##.", "..#", ".#.", "..#", "##."],
        '4' => ["#.#", "#.#", "###", "..#", "..#"],
        '5' => ["###", "#..", "##.", "..#", "##."],
        '6' => [".##", "#..", "###", "#.#", "###"],
        '7' => ["###", "..#", ".#.", ".#.", ".#."],
        '8' => ["###", "#.#", "###", "#.#", "###"],
        '9' => ["###", "#.#", "###", "..#", "##."],
        '-' => ["...", "...", "###", "...", "..."],
        '.' => ["...", "...", "...", "...", ".#."],
        ':' => ["...", ".#.", "...", ".#.", "..."],
        ' ' => ["...", "...", "...", "...", "..."],
        _ => return None,
    })
}

/// Draws `text` in white on a black box at the top-left corner of `image`, each font pixel `scale`
/// pixels wide. Characters the font lacks are skipped; text that does not fit is clipped.
pub fn stamp(image: &mut Image, text: &str, scale: u32) {
    let scale = scale.max(1);
    let glyphs: Vec<_> = text.chars().filter_map(glyph).collect();
    if glyphs.is_empty() {
        return;
    }
    // One pixel of padding around, one column between characters.
    let box_w = (glyphs.len() as u32 * 4 + 1) * scale;
    let box_h = 7 * scale;
    let mut set = |x: u32, y: u32, value: f32| {
        if x < image.width && y < image.height {
            image.pixels[(y * image.width + x) as usize] = [value; 3];
        }
    };
    for y in 0..box_h {
        for x in 0..box_w {
            set(x, y, 0.0);
        }
    }
    for (i, rows) in glyphs.iter().enumerate() {
        for (row, bits) in rows.iter().enumerate() {
            for (col, bit) in bits.chars().enumerate() {
                if bit != '#' {
                    continue;
                }
                let x0 = (1 + i as u32 * 4 + col as u32) * scale;
                let y0 = (1 + row as u32) * scale;
                for dy in 0..scale {
                    for dx in 0..scale {
                        set(x0 + dx, y0 + dy, 1.0);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamps_white_glyphs_on_black() {
        let mut image = Image::filled(40, 20, [0.5; 3]);
        stamp(&mut image, "T", 1);
        // 'T' top row is three white pixels at (1..4, 1); the padding is black.
        assert_eq!(image.get(0, 0), [0.0; 3]);
        for x in 1..4 {
            assert_eq!(image.get(x, 1), [1.0; 3]);
        }
        assert_eq!(image.get(1, 2), [0.0; 3]);
        assert_eq!(image.get(2, 5), [1.0; 3]);
        // Outside the box the image is untouched.
        assert_eq!(image.get(10, 10), [0.5; 3]);
    }

    #[test]
    fn clips_and_skips() {
        let mut image = Image::filled(3, 3, [0.5; 3]);
        stamp(&mut image, "POV-RAY ~ 0.0123", 4);
        assert_eq!(image.get(2, 2), [0.0; 3]);
        let mut untouched = Image::filled(3, 3, [0.5; 3]);
        stamp(&mut untouched, "~~", 1);
        assert_eq!(untouched, Image::filled(3, 3, [0.5; 3]));
    }

    #[test]
    fn every_label_character_has_a_glyph() {
        for c in "POV-Ray whitted FLIP: 0123456789.".chars() {
            assert!(glyph(c).is_some(), "{c}");
        }
    }
}
