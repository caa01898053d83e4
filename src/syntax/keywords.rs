//! POV-Ray's reserved words that are not expressions.
//!
//! POV-Ray 3.7 reserves about 500 words. Those that evaluate to a value (built-in functions such as
//! `sin` or `vrotate`, constants such as `x`, `pi`, `clock`, `true`, `version`) are not listed: the
//! grammar reads them as identifiers and the interpreter knows them. The colour prefixes `rgb`,
//! `rgbf`, ... `srgbft` are not listed either: they are prefix operators of expressions. Everything
//! else (object, texture, modifier and directive words) is here; such a word can never be an
//! identifier, and the grammar matches it on word boundaries (`translate_x` is an identifier).
//! `grammar/povray.pest` holds the same words in its `kw_list` rule (a test checks that they agree).

/// Sorted list of keywords that the grammar treats as [`crate::syntax::ast::ItemKind::Keyword`] or
/// block keywords (not identifiers).
pub static KEYWORDS: &[&str] = &[
    "aa_level", "aa_threshold", "absorption", "accuracy", "adaptive", "adc_bailout", "agate",
    "agate_turb", "albedo", "all", "all_intersections", "alpha", "altitude", "always_sample",
    "ambient", "ambient_light", "angle", "anisotropy", "aoi", "aperture", "append", "arc_angle",
    "area_illumination", "area_light", "array", "ascii", "assumed_gamma", "autostop", "average",
    "b_spline", "background", "bezier_spline", "bicubic_patch", "black_hole", "blob", "blue",
    "blur_samples", "bmp", "bokeh", "bounded_by", "box", "boxed", "bozo", "break", "brick",
    "brick_size", "brightness", "brilliance", "bump_map", "bump_size", "bumps", "camera", "case",
    "caustics", "cells", "charset", "checker", "circular", "clipped_by", "collect", "color",
    "color_map", "colour", "colour_map", "component", "composite", "cone", "confidence",
    "conic_sweep", "conserve_energy", "contained_by", "control0", "control1", "coords", "count",
    "crackle", "crand", "cube", "cubic", "cubic_spline", "cubic_wave", "cutaway_textures",
    "cylinder", "cylindrical", "debug", "declare", "default", "density", "density_file",
    "density_map", "dents", "deprecated", "df3", "difference", "diffuse", "direction", "disc",
    "dispersion", "dispersion_samples", "dist_exp", "distance", "distance_maximum",
    "double_illuminate", "dtag", "eccentricity", "else", "elseif", "emission", "end", "error",
    "error_bound", "evaluate", "expand_thresholds", "exponent", "exr", "exterior", "extinction",
    "face_indices", "facets", "fade_color", "fade_colour", "fade_distance", "fade_power",
    "falloff", "falloff_angle", "fclose", "filter", "finish", "fisheye", "flatness", "flip",
    "focal_point", "fog", "fog_alt", "fog_offset", "fog_type", "fopen", "for", "form", "frequency",
    "fresnel", "function", "gamma", "gather", "gif", "global", "global_lights", "global_settings",
    "gradient", "granite", "gray", "gray_threshold", "green", "hdr", "height_field", "hexagon",
    "hf_gray_16", "hierarchy", "hollow", "hypercomplex", "if", "ifdef", "iff", "ifndef",
    "image_map", "image_pattern", "importance", "include", "inside_vector", "interior",
    "interior_texture", "interpolate", "intersection", "intervals", "inverse", "ior", "irid",
    "irid_wavelength", "isosurface", "jitter", "jpeg", "julia", "julia_fractal", "lambda", "lathe",
    "leopard", "light_group", "light_source", "linear_spline", "linear_sweep", "load_file",
    "local", "location", "look_at", "looks_like", "low_error_factor", "macro", "magnet",
    "major_radius", "mandel", "map_type", "marble", "material", "material_map", "matrix",
    "max_gradient", "max_intersections", "max_iteration", "max_sample", "max_trace",
    "max_trace_level", "maximum_reuse", "media", "media_attenuation", "media_interaction", "merge",
    "mesh", "mesh2", "mesh_camera", "metallic", "method", "metric", "minimum_reuse", "mm_per_unit",
    "mortar", "natural_spline", "nearest_count", "no_bump_scale", "no_image", "no_radiosity",
    "no_reflection", "no_shadow", "noise_generator", "normal", "normal_indices", "normal_map",
    "normal_vectors", "number_of_sides", "number_of_tiles", "number_of_waves", "object", "octaves",
    "offset", "omega", "omnimax", "once", "onion", "open", "orient", "orientation", "orthographic",
    "ovus", "panoramic", "parallel", "parametric", "pass_through", "pattern", "pavement",
    "perspective", "pgm", "phase", "phong", "phong_size", "photons", "pigment", "pigment_map",
    "pigment_pattern", "planar", "plane", "png", "point_at", "poly", "poly_wave", "polygon",
    "polynomial", "pot", "ppm", "precision", "precompute", "premultiplied", "pretrace_end",
    "pretrace_start", "prism", "projected_through", "quadratic_spline", "quadric", "quartic",
    "quaternion", "quick_color", "quick_colour", "quilted", "radial", "radiosity", "radius",
    "rainbow", "ramp_wave", "range", "ratio", "read", "reciprocal", "recursion_limit", "red",
    "reflection", "reflection_exponent", "refraction", "render", "repeat", "right", "ripples",
    "rotate", "roughness", "samples", "save_file", "sblue", "scale", "scallop_wave", "scattering",
    "sgreen", "shadowless", "sine_wave", "sint16be", "sint16le", "sint32be", "sint32le", "sint8",
    "size", "sky", "sky_sphere", "slice", "slope", "slope_map", "smooth", "smooth_triangle",
    "solid", "sor", "spacing", "specular", "sphere", "sphere_sweep", "spherical", "spiral1",
    "spiral2", "spline", "split_union", "spotlight", "spotted", "square", "sred", "statistics",
    "steps", "strength", "sturm", "subsurface", "superellipsoid", "switch", "sys", "target",
    "text", "texture", "texture_list", "texture_map", "tga", "thickness", "threshold", "tiff",
    "tightness", "tile2", "tiles", "tiling", "tolerance", "toroidal", "torus", "transform",
    "translate", "translucency", "transmit", "triangle", "triangle_wave", "triangular", "ttf",
    "turb_depth", "turbulence", "type", "u_steps", "uint16be", "uint16le", "uint8",
    "ultra_wide_angle", "undef", "union", "up", "use_alpha", "use_color", "use_colour",
    "use_index", "utf8", "uv_indices", "uv_mapping", "uv_vectors", "v_steps", "variance",
    "vertex_vectors", "warning", "warp", "water_level", "waves", "while", "width", "wood",
    "wrinkles", "write", "xyz",
];

/// The directive names, for "did you mean" on an unknown `#word`.
pub static DIRECTIVES: &[&str] = &[
    "break", "case", "debug", "declare", "default", "else", "elseif", "end", "error", "fclose", "fopen",
    "for", "if", "ifdef", "ifndef", "include", "local", "macro", "range", "read", "render", "statistics",
    "switch", "undef", "version", "warning", "while", "write",
];

/// The table's own `&'static str` for `word`, if it is a keyword.
pub fn lookup(word: &str) -> Option<&'static str> {
    KEYWORDS.binary_search(&word).ok().map(|i| KEYWORDS[i])
}

/// Whether `word` is a keyword.
pub fn is_keyword(word: &str) -> bool {
    KEYWORDS.binary_search(&word).is_ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_sorted_and_unique() {
        assert!(KEYWORDS.windows(2).all(|w| w[0] < w[1]));
        assert!(DIRECTIVES.windows(2).all(|w| w[0] < w[1]));
    }

    #[test]
    fn grammar_lists_the_same_words() {
        let grammar = include_str!("../../grammar/povray.pest");
        let start = grammar.find("// BEGIN KEYWORDS").expect("marker");
        let end = grammar.find("// END KEYWORDS").expect("marker");
        let section = &grammar[start..end];
        let body = &section[section.find("kw_list").expect("rule")..];
        let mut words: Vec<&str> = Vec::new();
        // Every alternative is `"word"`; the `&"c"` look-aheads name single letters.
        for (i, piece) in body.split('"').enumerate() {
            if i % 2 == 1 && !body.split('"').nth(i - 1).unwrap_or("").ends_with('&') {
                words.push(piece);
            }
        }
        words.sort();
        assert_eq!(words, KEYWORDS.to_vec());
    }

    #[test]
    fn expression_words_are_not_keywords() {
        for w in ["x", "y", "z", "t", "u", "v", "pi", "clock", "sin", "vrotate", "concat", "str", "rgb", "true", "version"] {
            assert!(!is_keyword(w), "{w}");
        }
        for w in ["sphere", "box", "pigment", "translate", "color", "colour", "red", "array", "function"] {
            assert!(is_keyword(w), "{w}");
        }
    }
}
