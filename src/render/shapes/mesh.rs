//! Triangle meshes (mesh and mesh2): a [`crate::accel::TriMesh`] (shared vertices, 4-wide BVH,
//! watertight test) plus per-face shading data, shared between instances.

use glam::{DVec2, DVec3};

use super::ShapeHit;
use super::error::{max_abs, planar_in};
use crate::accel::{self, RayPre, TriMesh};
use crate::render::ray::{Aabb, Ray};

/// One mesh face: indices into the mesh's vertices, normals and uvs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeshFace {
    pub vertices: [u32; 3],
    /// Smooth triangles: indices into the (unit) normals.
    pub normals: Option<[u32; 3]>,
    pub uvs: Option<[u32; 3]>,
    /// Texture slot of the mesh (mapped per instance).
    pub texture: Option<u32>,
}

/// Shading data of the faces, indexed like the triangles the [`TriMesh`] was built from, in
/// parallel arrays that stay empty when no face has that kind of data (a plain 1M-triangle mesh
/// carries none of them). [`NONE`] marks a face without an entry.
#[derive(Debug, Clone, Default, PartialEq)]
struct FaceData {
    normals: Vec<[u32; 3]>,
    uvs: Vec<[u32; 3]>,
    textures: Vec<u32>,
}

/// The entry of a face without normals, uvs or a texture.
const NONE: u32 = u32::MAX;

/// Appends `value` as entry `face` of `list`, filling earlier faces with `none` the first time.
fn push_sparse<T: Copy>(list: &mut Vec<T>, face: usize, value: Option<T>, none: T) {
    if value.is_some() || !list.is_empty() {
        list.resize(face, none);
        list.push(value.unwrap_or(none));
    }
}

fn get_sparse(list: &[[u32; 3]], face: usize) -> Option<[u32; 3]> {
    list.get(face).copied().filter(|ix| ix[0] != NONE)
}

/// Whether the triangle on these (in-range) vertex indices has a nonzero, finite normal: the
/// faces a mesh keeps.
fn non_degenerate(vertices: &[DVec3], triple: [u32; 3]) -> bool {
    let p = triple.map(|i| vertices[i as usize]);
    let n = (p[1] - p[0]).cross(p[2] - p[0]);
    n.length_squared() > 0.0 && n.is_finite()
}

/// How many faces a face list drops before each kept face, from the sorted list `kept_before`
/// of [`MeshAccel::from_triples`], in a few instructions rather than a binary search over the
/// whole list: the build asks this four times per triangle (a sphere's poles drop a thousand
/// faces, which cost about 400 M instructions on a 1M-triangle mesh as a binary search).
struct Skips<'a> {
    kept_before: &'a [u32],
    /// `first[b]`: how many entries of `kept_before` are below `b << SKIP_SHIFT`.
    first: Vec<u32>,
}

/// Kept faces per entry of [`Skips::first`].
const SKIP_SHIFT: u32 = 12;

impl<'a> Skips<'a> {
    fn new(kept_before: &'a [u32], count: usize) -> Skips<'a> {
        let first = (0..=(count >> SKIP_SHIFT) + 1)
            .map(|b| kept_before.partition_point(|&x| (x as usize) < b << SKIP_SHIFT) as u32)
            .collect();
        Skips { kept_before, first }
    }

    /// The number of entries of `kept_before` not above `k` (`k < count`): those below `k`'s
    /// block, plus those in it up to `k` (the entries are sorted).
    #[inline(always)]
    fn before(&self, k: usize) -> usize {
        let b = k >> SKIP_SHIFT;
        let (lo, hi) = (self.first[b] as usize, self.first[b + 1] as usize);
        lo + self.kept_before[lo..hi].partition_point(|&x| x as usize <= k)
    }
}

/// A mesh ready for tracing.
#[derive(Debug, Clone)]
pub struct MeshAccel {
    tris: TriMesh,
    faces: FaceData,
    normals: Vec<DVec3>,
    uvs: Vec<DVec2>,
    pub inside_vector: Option<DVec3>,
}

impl PartialEq for MeshAccel {
    fn eq(&self, other: &MeshAccel) -> bool {
        std::ptr::eq(self, other)
    }
}

fn accel_ray(ray: &Ray) -> accel::Ray {
    accel::Ray::new(ray.origin, ray.dir)
}

impl MeshAccel {
    /// Builds the mesh; faces with out-of-range indices and degenerate triangles are dropped
    /// (POV-Ray drops degenerate mesh triangles too). `normals` must be unit vectors. The faces
    /// are streamed: only the kept index triples and the shading data some face uses are stored.
    pub fn new(
        vertices: impl AsRef<[DVec3]>,
        normals: Vec<DVec3>,
        uvs: Vec<DVec2>,
        faces: impl IntoIterator<Item = MeshFace>,
        inside_vector: Option<DVec3>,
    ) -> MeshAccel {
        let vertices = vertices.as_ref();
        let nv = vertices.len();
        let in_range =
            |ix: Option<[u32; 3]>, n: usize| ix.is_none_or(|i| i.iter().all(|&k| (k as usize) < n));
        let faces = faces.into_iter();
        let mut triples = Vec::with_capacity(faces.size_hint().0);
        let mut data = FaceData::default();
        for f in faces {
            if !in_range(Some(f.vertices), nv) {
                continue;
            }
            if !non_degenerate(vertices, f.vertices) {
                continue;
            }
            let k = triples.len();
            triples.push(f.vertices);
            let fnormals = f.normals.filter(|&i| in_range(Some(i), normals.len()));
            push_sparse(&mut data.normals, k, fnormals, [NONE; 3]);
            push_sparse(
                &mut data.uvs,
                k,
                f.uvs.filter(|&i| in_range(Some(i), uvs.len())),
                [NONE; 3],
            );
            push_sparse(&mut data.textures, k, f.texture, NONE);
        }
        for list in [&mut data.normals, &mut data.uvs] {
            if !list.is_empty() {
                list.resize(triples.len(), [NONE; 3]);
            }
            list.shrink_to_fit();
        }
        if !data.textures.is_empty() {
            data.textures.resize(triples.len(), NONE);
        }
        // Every index was checked above, so the build cannot fail.
        let tris = TriMesh::from_triangles(vertices, triples).unwrap_or_else(|_| {
            TriMesh::new(<&[DVec3]>::default(), &[]).expect("an empty mesh is always valid")
        });
        MeshAccel {
            tris,
            faces: data,
            normals,
            uvs,
            inside_vector: inside_vector.filter(|v| v.length_squared() > 0.0),
        }
    }

    /// [`MeshAccel::new`] for faces that are bare vertex index triples (mesh2 without normal or
    /// uv indices or textures), read from the caller's list rather than copied: the faces
    /// [`MeshAccel::new`] would drop (out of range or degenerate) are skipped through a sorted
    /// list of their indices, and the same triangles are built in the same order.
    pub fn from_triples(
        vertices: &[DVec3],
        triples: &[[u32; 3]],
        normals: Vec<DVec3>,
        uvs: Vec<DVec2>,
        inside_vector: Option<DVec3>,
    ) -> MeshAccel {
        let nv = vertices.len();
        let kept =
            |t: [u32; 3]| t.iter().all(|&k| (k as usize) < nv) && non_degenerate(vertices, t);
        // For each dropped face, the number of kept faces before it (ascending): kept face `k`
        // is face `k + j`, `j` the number of those numbers not above `k`.
        let mut kept_before = Vec::new();
        for (i, &t) in triples.iter().enumerate() {
            if !kept(t) {
                kept_before.push((i - kept_before.len()) as u32);
            }
        }
        let count = triples.len() - kept_before.len();
        let skips = Skips::new(&kept_before, count);
        let triple = |k: usize| triples[k + skips.before(k)];
        // Every kept index is in range, so the build cannot fail.
        let tris = TriMesh::from_fn(vertices, count, &triple).unwrap_or_else(|_| {
            TriMesh::new(<&[DVec3]>::default(), &[]).expect("an empty mesh is always valid")
        });
        MeshAccel {
            tris,
            faces: FaceData::default(),
            normals,
            uvs,
            inside_vector: inside_vector.filter(|v| v.length_squared() > 0.0),
        }
    }

    /// Number of triangles kept.
    pub fn len(&self) -> usize {
        self.tris.len()
    }

    /// Whether no triangle was kept.
    pub fn is_empty(&self) -> bool {
        self.tris.is_empty()
    }

    /// Bytes held by the mesh (triangles, BVH, shading data).
    pub fn memory_bytes(&self) -> usize {
        self.tris.memory_bytes()
            + (self.faces.normals.capacity() + self.faces.uvs.capacity()) * 12
            + self.faces.textures.capacity() * 4
            + self.normals.capacity() * 24
            + self.uvs.capacity() * 16
    }

    /// Bounds (a point at the origin for an empty mesh).
    pub fn bounds(&self) -> Aabb {
        match self.tris.bounds() {
            Some(b) => Aabb::new(b.min, b.max),
            None => Aabb::new(DVec3::ZERO, DVec3::ZERO),
        }
    }

    /// Nearest hit in `(tmin, tmax)`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let pre = RayPre::new(&accel_ray(ray));
        let h = self.tris.closest(&pre, tmin.max(0.0), tmax)?;
        Some(self.shape_hit(ray, &h, (tmin, tmax)))
    }

    /// [`MeshAccel::intersect`] for each ray of `rays`, ray `i` in `(tmin, tmax[i])`, traced in
    /// packets (see [`TriMesh::closest_batch_within`]): `out[i]` is exactly
    /// `self.intersect(&rays[i], tmin, tmax[i])`. Neighbouring rays should be neighbours in
    /// `rays`; `tmax` and `out` must be as long as `rays`.
    pub fn intersect_batch(
        &self,
        rays: &[Ray],
        tmin: f64,
        tmax: &[f64],
        out: &mut [Option<ShapeHit>],
    ) {
        let pres: Vec<RayPre> = rays.iter().map(|r| RayPre::new(&accel_ray(r))).collect();
        let mut hits = vec![None; rays.len()];
        self.tris
            .closest_batch_within(&pres, tmin.max(0.0), tmax, &mut hits);
        for (((o, h), ray), &tmax) in out.iter_mut().zip(&hits).zip(rays).zip(tmax) {
            *o = h.as_ref().map(|h| self.shape_hit(ray, h, (tmin, tmax)));
        }
    }

    /// The shading hit of the triangle hit `h` of `ray` in `interval`: its `t` refined onto the
    /// triangle's plane, its normals, uv and face texture.
    #[inline(always)]
    fn shape_hit(&self, ray: &Ray, h: &accel::MeshHit, (tmin, tmax): (f64, f64)) -> ShapeHit {
        let face = h.triangle as usize;
        let b = [1.0 - h.u - h.v, h.u, h.v];
        let p = h.corners;
        let magnitude = max_abs(p[0]).max(max_abs(p[1])).max(max_abs(p[2]));
        let (t, error) = planar_in(
            ray,
            h.t,
            (tmin, tmax),
            h.normal,
            h.normal.dot(p[0]),
            magnitude,
        );
        let mut normal = h.normal;
        let mut shading = None;
        if let Some(ix) = get_sparse(&self.faces.normals, face) {
            let n = ix.map(|i| self.normals[i as usize]);
            let s = n[0] * b[0] + n[1] * b[1] + n[2] * b[2];
            if s.length_squared() > 0.0 && s.is_finite() {
                // Keep the geometric normal on the side the shading normal chose.
                if s.dot(normal) < 0.0 {
                    normal = -normal;
                }
                shading = Some(s);
            }
        }
        let uv = match get_sparse(&self.faces.uvs, face) {
            Some(ix) => {
                let uv = ix.map(|i| self.uvs[i as usize]);
                uv[0] * b[0] + uv[1] * b[1] + uv[2] * b[2]
            }
            // POV-Ray gives mesh triangles without uv_vectors the uv <0, 0> at every corner.
            None => DVec2::ZERO,
        };
        ShapeHit {
            t,
            normal,
            shading,
            uv,
            face_texture: self
                .faces
                .textures
                .get(face)
                .copied()
                .filter(|&t| t != NONE),
            error,
        }
    }

    /// Whether [`MeshAccel::intersect`] finds a hit in `(tmin, tmax)`: any-hit traversal, which
    /// stops at the first triangle hit and skips the refinement (shadow rays).
    #[inline]
    pub fn occludes(&self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        let pre = RayPre::new(&accel_ray(ray));
        self.tris.any(&pre, tmin.max(0.0), tmax)
    }

    /// With an `inside_vector`: odd number of crossings along it; without: never inside.
    pub fn inside(&self, p: DVec3) -> bool {
        let Some(v) = self.inside_vector else {
            return false;
        };
        let pre = RayPre::new(&accel::Ray::new(p, v));
        self.tris.count_hits(&pre, 0.0, f64::INFINITY) % 2 == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Skips::before` agrees with a binary search over the whole list, for lists with runs of
    /// equal entries (consecutive dropped faces) on and across block boundaries.
    #[test]
    fn skips_match_a_search_of_the_whole_list() {
        let s = 1usize << SKIP_SHIFT;
        let count = 3 * s + 17;
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |m: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % m as u64) as usize
        };
        for round in 0..40 {
            let mut list: Vec<u32> = match round % 4 {
                0 => Vec::new(),
                1 => vec![0; 1 + next(50)],
                2 => vec![(s - 1) as u32; 1000]
                    .into_iter()
                    .chain(std::iter::repeat_n(s as u32, 7))
                    .collect(),
                _ => (0..next(300)).map(|_| next(count + 1) as u32).collect(),
            };
            list.sort_unstable();
            let skips = Skips::new(&list, count);
            for k in (0..count)
                .step_by(1 + next(7))
                .chain([0, s - 1, s, count - 1])
            {
                let want = list.partition_point(|&b| b as usize <= k);
                assert_eq!(skips.before(k), want, "k {k}, round {round}");
            }
        }
    }

    /// A closed octahedron of unit radius.
    fn octahedron() -> MeshAccel {
        let v = vec![
            DVec3::X,
            -DVec3::X,
            DVec3::Y,
            -DVec3::Y,
            DVec3::Z,
            -DVec3::Z,
        ];
        let mut faces = Vec::new();
        for (a, b) in [(0, 4), (4, 1), (1, 5), (5, 0)] {
            faces.push(MeshFace {
                vertices: [a, b, 2],
                ..MeshFace::default()
            });
            faces.push(MeshFace {
                vertices: [b, a, 3],
                ..MeshFace::default()
            });
        }
        MeshAccel::new(
            v,
            Vec::new(),
            Vec::new(),
            faces,
            Some(DVec3::new(0.3, 1.0, 0.2)),
        )
    }

    #[test]
    fn inside_counts_crossings() {
        let m = octahedron();
        assert!(m.inside(DVec3::new(0.1, 0.1, 0.1)));
        assert!(!m.inside(DVec3::new(0.9, 0.9, 0.0)));
        assert!(!m.inside(DVec3::new(3.0, 0.0, 0.0)));
    }

    #[test]
    fn hit_distance_and_uv() {
        let m = octahedron();
        let h = m
            .intersect(
                &Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z),
                1e-4,
                f64::INFINITY,
            )
            .expect("hit");
        assert!((h.t - 2.0).abs() < 1e-12, "{}", h.t);
        // Behind tmax nothing is found.
        assert!(
            m.intersect(&Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z), 1e-4, 1.5)
                .is_none()
        );
    }

    #[test]
    fn drops_bad_faces() {
        let faces = [
            MeshFace {
                vertices: [0, 1, 2],
                ..MeshFace::default()
            },
            MeshFace {
                vertices: [0, 1, 9],
                ..MeshFace::default()
            },
            MeshFace {
                vertices: [0, 0, 2],
                ..MeshFace::default()
            },
        ];
        let m = MeshAccel::new(
            vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            Vec::new(),
            Vec::new(),
            faces,
            None,
        );
        assert_eq!(m.len(), 1);
    }

    #[test]
    fn triples_skip_the_faces_new_drops() {
        // A fan of triangles in z = 0 at growing x, with a degenerate and an out-of-range face
        // between them: both builds keep the same faces and find the same hits.
        let mut v = Vec::new();
        let mut faces = Vec::new();
        for i in 0..6u32 {
            let x = f64::from(i);
            v.extend([
                DVec3::new(x, 0.0, 0.0),
                DVec3::new(x + 0.9, 0.0, 0.0),
                DVec3::new(x, 0.9, 0.0),
            ]);
            faces.push([3 * i, 3 * i + 1, 3 * i + 2]);
            faces.push([3 * i, 3 * i, 3 * i + 1]);
        }
        faces.insert(3, [0, 1, 99]);
        let all = faces.iter().map(|&vertices| MeshFace {
            vertices,
            ..MeshFace::default()
        });
        let a = MeshAccel::new(&v, Vec::new(), Vec::new(), all, None);
        let b = MeshAccel::from_triples(&v, &faces, Vec::new(), Vec::new(), None);
        assert_eq!((a.len(), b.len()), (6, 6));
        for i in 0..24 {
            let o = DVec3::new(0.25 * f64::from(i), 0.2, -1.0);
            let ray = Ray::new(o, DVec3::Z);
            let (ha, hb) = (a.intersect(&ray, 0.0, 10.0), b.intersect(&ray, 0.0, 10.0));
            assert_eq!(
                ha.map(|h| h.t.to_bits()),
                hb.map(|h| h.t.to_bits()),
                "ray {i}"
            );
            assert_eq!(ha.is_some(), (0.25 * f64::from(i)) % 1.0 < 0.7, "ray {i}");
        }
    }
}
