//! Light sources and their attenuation (semantics reference §3.8).

use glam::DVec3;

use super::area_light::AreaLight;
use super::shade::{light_fade, smooth_step};

/// Light shapes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightKind {
    Point,
    /// `axis` = unit vector from the light to `point_at`; cosines of the half-angles.
    Spot {
        axis: DVec3,
        cos_radius: f64,
        cos_falloff: f64,
        tightness: f64,
    },
    /// Distances from the axis in world units.
    Cylinder {
        axis: DVec3,
        radius: f64,
        falloff: f64,
        tightness: f64,
    },
}

/// A lowered light.
#[derive(Debug, Clone, PartialEq)]
pub struct Light {
    pub kind: LightKind,
    pub location: DVec3,
    pub color: DVec3,
    /// `parallel`: the unit direction from the light toward `point_at`.
    pub parallel: Option<DVec3>,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub shadowless: bool,
    /// `area_light`: sampled over its area (see [`crate::render::area_light`]); `None` for lights
    /// that are a single point.
    pub area: Option<Box<AreaLight>>,
}

/// The light as seen from one point: unit direction to the light, shadow-ray length, colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSample {
    pub dir: DVec3,
    pub distance: f64,
    pub color: DVec3,
}

impl Light {
    /// Direction, distance and attenuated colour at `p` (before shadows); `None` when no light arrives.
    /// For an area light this is the light as seen at its centre.
    #[inline]
    pub fn sample(&self, p: DVec3) -> Option<LightSample> {
        // A point light without fade (most lights): its attenuation is exactly 1, so its colour
        // arrives unchanged (the general code multiplies by 1.0: the same numbers).
        if self.parallel.is_none()
            && matches!(self.kind, LightKind::Point)
            && !(self.fade_power > 0.0 && self.fade_distance != 0.0)
        {
            let to_light = self.location - p;
            let d = to_light.length();
            if d.is_nan() || d <= 0.0 || self.color.abs().max_element() < 1e-10 {
                return None;
            }
            return Some(LightSample {
                dir: to_light / d,
                distance: d,
                color: self.color,
            });
        }
        self.sample_attenuated(p)
    }

    /// [`Light::sample`] for spot, cylinder, parallel and fading lights.
    #[inline(never)]
    fn sample_attenuated(&self, p: DVec3) -> Option<LightSample> {
        let to_light = self.location - p;
        let (dir, distance) = match (self.parallel, self.kind) {
            (Some(d), _) | (None, LightKind::Cylinder { axis: d, .. }) => {
                // Parallel (and cylinder) lights come from one direction; the shadow ray ends at the
                // plane through the light perpendicular to it.
                (-d, to_light.dot(-d))
            }
            _ => {
                let d = to_light.length();
                if d.is_nan() || d <= 0.0 {
                    return None;
                }
                (to_light / d, d)
            }
        };
        let att = self.attenuation(p, dir, distance)?;
        let color = self.color * att;
        if color.abs().max_element() < 1e-10 {
            return None;
        }
        Some(LightSample {
            dir,
            distance,
            color,
        })
    }

    /// Like [`Light::sample`] but without spot/cylinder/fade attenuation (`area_illumination`
    /// attenuates each of its samples instead, as POV-Ray does).
    pub fn sample_unattenuated(&self, p: DVec3) -> Option<LightSample> {
        let (dir, distance) = self.toward(p, DVec3::ZERO)?;
        if self.color.abs().max_element() < 1e-10 {
            return None;
        }
        Some(LightSample {
            dir,
            distance,
            color: self.color,
        })
    }

    /// Unit direction from `p` toward the light position `location + offset`, and the shadow-ray
    /// length (POV-Ray's `ComputeOneWhiteLightRay`). Parallel and cylinder area lights aim each
    /// sample from `point_at`, so their samples arrive from slightly different directions.
    pub fn toward(&self, p: DVec3, offset: DVec3) -> Option<(DVec3, f64)> {
        let pos = self.location + offset;
        let (mut dir, mut distance) = match (self.kind, &self.area) {
            (LightKind::Cylinder { axis, .. }, Some(a)) => {
                let d = (pos - a.point_at).try_normalize().unwrap_or(-axis);
                (d, (pos - p).dot(d))
            }
            (LightKind::Cylinder { axis, .. }, None) => (-axis, (pos - p).dot(-axis)),
            _ => {
                let v = pos - p;
                let d = v.length();
                if d.is_nan() || d <= 0.0 {
                    return None;
                }
                (v / d, d)
            }
        };
        if let Some(d) = self.parallel {
            match &self.area {
                Some(a) => {
                    let v1 = (pos - a.point_at).try_normalize().unwrap_or(-d);
                    distance *= v1.dot(dir);
                    dir = v1;
                }
                None => {
                    distance *= -d.dot(dir);
                    dir = -d;
                }
            }
        }
        distance.is_finite().then_some((dir, distance))
    }

    /// Spot/cylinder profile times distance fade for light arriving at `p` along `dir` (unit, from `p`
    /// toward the light) from `distance` away (POV-Ray's `Attenuate_Light`); `None` outside the beam.
    #[inline]
    pub fn attenuation(&self, p: DVec3, dir: DVec3, distance: f64) -> Option<f64> {
        let mut att = 1.0;
        match self.kind {
            LightKind::Point => {}
            LightKind::Spot {
                axis,
                cos_radius,
                cos_falloff,
                tightness,
            } => {
                let cos_phi = -dir.dot(axis);
                if cos_phi <= 0.0 {
                    return None;
                }
                att = if tightness == 0.0 {
                    1.0
                } else {
                    cos_phi.powf(tightness)
                };
                if cos_phi < cos_radius {
                    att *= smooth_step(cos_falloff, cos_radius, cos_phi);
                }
            }
            LightKind::Cylinder {
                axis,
                radius,
                falloff,
                tightness,
            } => {
                let along = (p - self.location).dot(axis);
                if along < 0.0 {
                    return None;
                }
                let len = ((p - self.location) - axis * along).length();
                if len >= falloff {
                    return None;
                }
                let k = 1.0 - len / falloff;
                att = if tightness == 0.0 {
                    1.0
                } else {
                    k.powf(tightness)
                };
                if len > radius {
                    att *= smooth_step(0.0, 1.0 - radius / falloff, k);
                }
            }
        }
        Some(att * light_fade(distance, self.fade_distance, self.fade_power))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spotlight_profile() {
        // radius 20, falloff 40, tightness 0: full inside 20°, smooth to 0 at 40°.
        let l = Light {
            kind: LightKind::Spot {
                axis: -DVec3::Y,
                cos_radius: 20f64.to_radians().cos(),
                cos_falloff: 40f64.to_radians().cos(),
                tightness: 0.0,
            },
            location: DVec3::new(0.0, 10.0, 0.0),
            color: DVec3::ONE,
            parallel: None,
            fade_distance: 0.0,
            fade_power: 0.0,
            shadowless: false,
            area: None,
        };
        let at = |deg: f64| {
            let p = DVec3::new(10.0 * deg.to_radians().tan(), 0.0, 0.0);
            l.sample(p).map_or(0.0, |s| s.color.x)
        };
        assert_eq!(at(10.0), 1.0);
        assert_eq!(at(45.0), 0.0);
        let c30 = 30f64.to_radians().cos();
        let (lo, hi) = (40f64.to_radians().cos(), 20f64.to_radians().cos());
        let s = (c30 - lo) / (hi - lo);
        assert!((at(30.0) - s * s * (3.0 - 2.0 * s)).abs() < 1e-12);
    }

    #[test]
    fn parallel_area_samples_aim_from_point_at() {
        // POV-Ray's `ComputeOneWhiteLightRay`: each sample of a parallel area light arrives along
        // `normalize(sample − point_at)`, the shadow ray ending at the sample's plane.
        let area = AreaLight {
            axis1: DVec3::new(2.0, 0.0, 0.0),
            axis2: DVec3::Z,
            size1: 3,
            size2: 1,
            adaptive: 100,
            jitter: false,
            circular: false,
            orient: false,
            full_area: false,
            point_at: DVec3::ZERO,
        };
        let l = Light {
            kind: LightKind::Point,
            location: DVec3::new(0.0, 10.0, 0.0),
            color: DVec3::ONE,
            parallel: Some(-DVec3::Y),
            fade_distance: 0.0,
            fade_power: 0.0,
            shadowless: false,
            area: Some(Box::new(area)),
        };
        let p = DVec3::new(0.5, 0.0, 0.0);
        let (d0, t0) = l.toward(p, DVec3::ZERO).expect("centre");
        assert!((d0 - DVec3::Y).length() < 1e-12 && (t0 - 10.0).abs() < 1e-12);
        let (d1, t1) = l.toward(p, DVec3::X).expect("sample");
        let v1 = DVec3::new(1.0, 10.0, 0.0).normalize();
        assert!((d1 - v1).length() < 1e-12, "{d1}");
        // |sample − p| · cos(angle between v1 and the direction to the sample).
        let to = DVec3::new(0.5, 10.0, 0.0);
        assert!(
            (t1 - to.length() * v1.dot(to.normalize())).abs() < 1e-12,
            "{t1}"
        );
    }
}
