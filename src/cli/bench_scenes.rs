//! The benchmark suite's scenes, generated as SDL text (big meshes are never committed).

use std::fmt::Write;

/// One benchmark scene.
#[derive(Debug, Clone)]
pub struct BenchScene {
    pub name: &'static str,
    /// What it measures.
    pub about: &'static str,
    pub text: String,
}

const HEADER: &str = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n";

/// The vertices and index triples of [`mesh_sphere`] (before its 6-decimal printing): a closed,
/// bumpy latitude/longitude sphere of about `triangles` triangles. The accel micro-benchmark
/// traces this mesh directly.
pub fn mesh_sphere_geometry(triangles: usize) -> (Vec<glam::DVec3>, Vec<[u32; 3]>) {
    // A lat/long grid of n×2n quads has 4n² triangles (two per quad, poles included as slivers).
    let n = ((triangles as f64 / 4.0).sqrt().ceil() as usize).max(4);
    let (rows, cols) = (n, 2 * n);
    let mut vertices = Vec::with_capacity((rows + 1) * cols);
    for i in 0..=rows {
        let theta = std::f64::consts::PI * i as f64 / rows as f64;
        for j in 0..cols {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / cols as f64;
            let r = 1.0 + 0.03 * (7.0 * theta).sin() * (9.0 * phi).cos();
            vertices.push(glam::DVec3::new(
                r * theta.sin() * phi.cos(),
                r * theta.cos(),
                r * theta.sin() * phi.sin(),
            ));
        }
    }
    let mut faces = Vec::with_capacity(rows * cols * 2);
    for i in 0..rows {
        for j in 0..cols {
            let a = (i * cols + j) as u32;
            let b = (i * cols + (j + 1) % cols) as u32;
            let c = a + cols as u32;
            let d = b + cols as u32;
            faces.push([a, c, b]);
            faces.push([b, c, d]);
        }
    }
    (vertices, faces)
}

/// A closed, bumpy sphere of about `triangles` triangles as a mesh2 (latitude/longitude grid).
pub fn mesh_sphere(triangles: usize) -> String {
    let (vertices, faces) = mesh_sphere_geometry(triangles);
    let mut s = String::with_capacity(triangles * 60);
    s.push_str("mesh2 {\n vertex_vectors { ");
    let _ = write!(s, "{}", vertices.len());
    for v in &vertices {
        let _ = write!(s, ",\n<{:.6},{:.6},{:.6}>", v.x, v.y, v.z);
    }
    s.push_str(" }\n face_indices { ");
    let _ = write!(s, "{}", faces.len());
    for pair in faces.chunks(2) {
        let _ = write!(s, ",\n<{},{},{}>", pair[0][0], pair[0][1], pair[0][2]);
        if let Some(f) = pair.get(1) {
            let _ = write!(s, ",<{},{},{}>", f[0], f[1], f[2]);
        }
    }
    s.push_str(" }\n inside_vector y\n}\n");
    s
}

fn camera(loc: &str, look: &str, angle: f64) -> String {
    format!(
        "camera {{ location {loc} look_at {look} angle {angle} right x*image_width/image_height }}\n"
    )
}

/// The suite, in the order it runs.
pub fn suite() -> Vec<BenchScene> {
    let mut v = Vec::new();
    v.push(BenchScene {
        name: "whitted",
        about: "Whitted's 1979 scene: reflection, refraction, shadows",
        text: include_str!("../../examples/whitted.pov").to_string(),
    });
    for (name, tris) in [("mesh_100k", 100_000usize), ("mesh_1m", 1_000_000)] {
        let mut t = String::from(HEADER);
        t.push_str(&camera("<0, 0.6, -3.2>", "<0, 0, 0>", 45.0));
        t.push_str(
            "light_source { <-5, 8, -6> color rgb 1 }\nbackground { color rgb <0.3, 0.4, 0.6> }\n",
        );
        t.push_str("#declare M = ");
        t.push_str(&mesh_sphere(tris));
        t.push_str("object { M pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.5 } }\n");
        t.push_str("plane { y, -1.1 pigment { color rgb 0.7 } }\n");
        v.push(BenchScene {
            name: if tris == 100_000 {
                "mesh_100k"
            } else {
                "mesh_1m"
            },
            about: if tris == 100_000 {
                "a 100,000-triangle mesh2"
            } else {
                "a 1,000,000-triangle mesh2"
            },
            text: t,
        });
        let _ = name;
    }
    {
        let mut t = String::from(HEADER);
        t.push_str(&camera("<0, 30, -60>", "<0, 0, 0>", 55.0));
        t.push_str("light_source { <-30, 60, -40> color rgb 1 }\nbackground { color rgb <0.2, 0.2, 0.3> }\n");
        t.push_str("#declare R = seed(7);\n#for (I, 0, 99)\n #for (J, 0, 99)\n");
        t.push_str("  sphere { <I - 49.5, rand(R) * 2, J - 49.5>, 0.45\n");
        t.push_str("   pigment { color rgb <rand(R), rand(R), rand(R)> } finish { phong 0.4 } }\n #end\n#end\n");
        t.push_str("plane { y, -0.5 pigment { color rgb 0.5 } }\n");
        v.push(BenchScene {
            name: "spheres_10k",
            about: "10,000 spheres",
            text: t,
        });
    }
    {
        let mut t = String::from(HEADER);
        t.push_str(&camera("<0, 9, -16>", "<0, 0, 0>", 50.0));
        t.push_str("light_source { <-10, 20, -15> color rgb 1 }\nlight_source { <10, 10, -10> color rgb 0.4 }\n");
        t.push_str("plane { y, -1 pigment { checker color rgb 1 color rgb 0.6 } }\n");
        t.push_str("#for (I, -4, 4)\n #for (J, -2, 2)\n  difference {\n   intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } }\n");
        t.push_str("   cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 } cylinder { -z*2, z*2, 0.4 }\n");
        t.push_str("   rotate <I*10, J*20, 0> translate <I*2.1, 0, J*2.1>\n");
        t.push_str("   pigment { color rgb <0.5 + I/10, 0.6, 0.5 - J/6> } finish { phong 0.6 reflection 0.1 }\n  }\n #end\n#end\n");
        v.push(BenchScene {
            name: "csg",
            about: "45 CSG objects of 5 primitives each",
            text: t,
        });
    }
    {
        let mut t = String::from(HEADER);
        t.push_str(&camera("<0, 2.5, -7>", "<0, 0.8, 0>", 50.0));
        t.push_str("light_source { <-6, 10, -8> color rgb 1 }\n");
        t.push_str("sky_sphere { pigment { gradient y color_map { [0 rgb <0.8, 0.85, 1>] [1 rgb <0.2, 0.3, 0.8>] } } }\n");
        t.push_str("plane { y, 0 pigment { checker color rgb 1 color rgb <0.3, 0.3, 0.35> } }\n");
        t.push_str("sphere { <-2, 1, 0>, 1 pigment { bozo turbulence 0.4 color_map { [0 rgb <1, 0.9, 0.6>] [1 rgb <0.6, 0.2, 0.1>] } scale 0.4 } }\n");
        t.push_str("sphere { <0, 1, 0>, 1 pigment { wood turbulence 0.1 color_map { [0 rgb <0.9, 0.6, 0.3>] [1 rgb <0.5, 0.25, 0.1>] } scale 0.15 rotate x*80 } }\n");
        t.push_str("sphere { <2, 1, 0>, 1 pigment { granite color_map { [0 rgb 0.9] [1 rgb 0.2] } } normal { bumps 0.4 scale 0.2 } finish { phong 0.7 } }\n");
        v.push(BenchScene {
            name: "textured",
            about: "bozo, wood, granite, bumps, gradient sky",
            text: t,
        });
    }
    {
        let mut t = String::from(HEADER);
        t.push_str("camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height\n");
        t.push_str("  aperture 0.4 blur_samples 20 focal_point <0, 1, 0> }\n");
        t.push_str("light_source { <-4, 8, -6> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 8, 8 adaptive 1 jitter }\n");
        t.push_str("plane { y, 0 pigment { checker color rgb 1 color rgb 0.4 } }\n");
        t.push_str("#for (I, -3, 3)\n sphere { <I*1.1, 0.5, I*1.5>, 0.5 pigment { color rgb <0.8, 0.4 + I/8, 0.2> } finish { phong 0.5 } }\n#end\n");
        v.push(BenchScene {
            name: "area_focal",
            about: "an area light and focal blur",
            text: t,
        });
    }
    v
}

#[cfg(test)]
mod tests {
    #[test]
    fn mesh_sphere_has_about_the_asked_triangle_count() {
        let text = super::mesh_sphere(10_000);
        // Each quad writes its two triangles as `<a,c,b>,<b,c,d>`.
        let faces = 2 * text.matches(">,<").count();
        assert!((9_000..=12_000).contains(&faces), "{faces} faces");
    }
}
