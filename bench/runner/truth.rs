//! The exact picture of the lit sphere scene (`bench/lit_sphere.c`): for
//! every pixel centre, the ray of the scene's projection, where it meets the
//! TRUE sphere (not the tessellated one), and the OpenGL 1.x lighting
//! equation evaluated there with the true normal, all in f64; colours
//! converted as GL converts them (clamped to [0, 1], times 255, rounded).
//!
//! THIS IS THE REFERENCE, NOT THE RENDERER. It is written from the equations
//! of the OpenGL 1.5 specification (section 2.14.1, "Lighting") on its own,
//! and never calls softgl: the renderer's lighting equation lives in
//! `src/pipeline/light.rs`, and the point of this module is to be an
//! independent implementation that softgl's pictures (and Mesa's) are
//! measured against. Everything the picture depends on is read from the
//! `# param` lines the program prints, so the scene's numbers exist once, in
//! the C program.
//!
//! What it models is what lit_sphere uses: a perspective frustum, a full
//! viewport, one sphere, lights that are directional or positional with
//! attenuation (no spotlights), the global ambient, the local or the
//! infinite viewer, one-sided lighting of the front material.

/// The specular term.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Specular {
    /// OpenGL's (n·ĥ)^s, ĥ the normalized halfway vector.
    Blinn,
    /// Phong's original (v·r)^s, r = 2(l·n)n − l.
    Phong,
}

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: V3, k: f64) -> V3 {
    [a[0] * k, a[1] * k, a[2] * k]
}

fn length(a: V3) -> f64 {
    dot(a, a).sqrt()
}

fn unit(a: V3) -> V3 {
    let l = length(a);
    if l > 0.0 { scale(a, 1.0 / l) } else { a }
}

/// A light source in eye coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    /// w = 0: directional, towards (x, y, z); else positional at xyz / w.
    pub position: [f64; 4],
    pub ambient: [f64; 4],
    pub diffuse: [f64; 4],
    pub specular: [f64; 4],
    /// constant, linear, quadratic
    pub attenuation: [f64; 3],
}

/// The front material.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f64; 4],
    pub diffuse: [f64; 4],
    pub specular: [f64; 4],
    pub emission: [f64; 4],
    pub shininess: f64,
}

/// The lighting state of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    pub global_ambient: [f64; 4],
    /// GL_LIGHT_MODEL_LOCAL_VIEWER: the eye at the origin (else at infinity
    /// along +z).
    pub local_viewer: bool,
    pub material: Material,
    pub lights: Vec<Light>,
}

/// The colour (r, g, b, a), unclamped, that the OpenGL 1.x lighting
/// equation gives at eye-space point `p` with unit normal `n`:
///
///   c = e + a_m·a_global + Σ att·(a_m·a_l + (n⊙l)·d_m·d_l + f·(n⊙ĥ)^s·s_m·s_l)
///
/// with l the unit vector towards the light, ĥ = unit(l + v) and v towards
/// the eye (local viewer) or (0, 0, 1); f = 1 when n⊙l > 0, else 0; ⊙ the
/// dot product clamped at 0; att = 1/(k0 + k1·d + k2·d²) for positional
/// lights at distance d, 1 for directional ones. With [`Specular::Phong`]
/// the specular factor is (v⊙r)^s, r = 2(l·n)n − l. Alpha is the diffuse
/// alpha of the material.
pub fn shade(lighting: &Lighting, p: V3, n: V3, specular: Specular) -> [f64; 4] {
    let m = &lighting.material;
    let mut c = [0.0; 3];
    for (k, ck) in c.iter_mut().enumerate() {
        *ck = m.emission[k] + m.ambient[k] * lighting.global_ambient[k];
    }
    let v = if lighting.local_viewer {
        unit(scale(p, -1.0))
    } else {
        [0.0, 0.0, 1.0]
    };
    for light in &lighting.lights {
        let [x, y, z, w] = light.position;
        let (l, att) = if w == 0.0 {
            (unit([x, y, z]), 1.0)
        } else {
            let to_light = sub([x / w, y / w, z / w], p);
            let d = length(to_light);
            let [k0, k1, k2] = light.attenuation;
            (unit(to_light), 1.0 / (k0 + k1 * d + k2 * d * d))
        };
        let n_dot_l = dot(n, l).max(0.0);
        let spec = if n_dot_l > 0.0 {
            let base = match specular {
                Specular::Blinn => dot(n, unit(add(l, v))),
                Specular::Phong => {
                    let r = sub(scale(n, 2.0 * dot(l, n)), l);
                    dot(v, r)
                }
            };
            base.max(0.0).powf(m.shininess)
        } else {
            0.0
        };
        for (k, ck) in c.iter_mut().enumerate() {
            *ck += att
                * (m.ambient[k] * light.ambient[k]
                    + n_dot_l * m.diffuse[k] * light.diffuse[k]
                    + spec * m.specular[k] * light.specular[k]);
        }
    }
    [c[0], c[1], c[2], m.diffuse[3]]
}

/// A colour component as GL stores it in an 8-bit buffer: clamped to
/// [0, 1], times 255, rounded to the nearest integer.
pub fn to_byte(c: f64) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The lit sphere scene, as `bench/lit_sphere.c` describes it.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// glFrustum's left, right, bottom, top, near, far.
    pub frustum: [f64; 6],
    /// x, y, width, height; the viewport is the whole picture.
    pub viewport: [u32; 4],
    /// The sphere's centre in eye coordinates, and its radius.
    pub centre: V3,
    pub radius: f64,
    pub lighting: Lighting,
}

/// Reads the scene from the `# param NAME VALUES...` lines of the program's
/// output.
pub fn parse_scene(stdout: &str) -> Result<Scene, String> {
    let mut params: Vec<(&str, Vec<f64>)> = Vec::new();
    for line in stdout.lines() {
        let Some(rest) = line.strip_prefix("# param ") else {
            continue;
        };
        let mut words = rest.split_whitespace();
        let Some(name) = words.next() else { continue };
        let values = words
            .map(|w| w.parse::<f64>().map_err(|_| format!("bad number `{w}` in `{line}`")))
            .collect::<Result<Vec<f64>, String>>()?;
        params.push((name, values));
    }
    let get = |name: &str, n: usize| -> Result<Vec<f64>, String> {
        let (_, v) = params
            .iter()
            .find(|(k, _)| *k == name)
            .ok_or_else(|| format!("the program printed no `# param {name}`"))?;
        if v.len() != n {
            return Err(format!("`# param {name}` has {} values, not {n}", v.len()));
        }
        Ok(v.clone())
    };
    let four = |name: &str| -> Result<[f64; 4], String> {
        let v = get(name, 4)?;
        Ok([v[0], v[1], v[2], v[3]])
    };
    let frustum = get("frustum", 6)?;
    let viewport = get("viewport", 4)?;
    let sphere = get("sphere", 4)?;
    let mut lights = Vec::new();
    for i in 0..8 {
        let key = |what: &str| format!("light{i}_{what}");
        if !params.iter().any(|(k, _)| *k == key("position")) {
            continue;
        }
        let att = get(&key("attenuation"), 3)?;
        lights.push(Light {
            position: four(&key("position"))?,
            ambient: four(&key("ambient"))?,
            diffuse: four(&key("diffuse"))?,
            specular: four(&key("specular"))?,
            attenuation: [att[0], att[1], att[2]],
        });
    }
    if viewport[0] != 0.0 || viewport[1] != 0.0 || viewport[2] < 1.0 || viewport[3] < 1.0 {
        return Err("the viewport must be the whole picture, from (0, 0)".to_string());
    }
    Ok(Scene {
        frustum: [frustum[0], frustum[1], frustum[2], frustum[3], frustum[4], frustum[5]],
        viewport: [0, 0, viewport[2] as u32, viewport[3] as u32],
        centre: [sphere[0], sphere[1], sphere[2]],
        radius: sphere[3],
        lighting: Lighting {
            global_ambient: four("global_ambient")?,
            local_viewer: get("local_viewer", 1)?[0] != 0.0,
            material: Material {
                ambient: four("material_ambient")?,
                diffuse: four("material_diffuse")?,
                specular: four("material_specular")?,
                emission: four("material_emission")?,
                shininess: get("material_shininess", 1)?[0],
            },
            lights,
        },
    })
}

/// The exact picture: per pixel, top row first (as the programs write
/// their PAM files), the RGBA bytes where the sphere covers the pixel
/// centre, `None` where it does not.
pub struct Truth {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Option<[u8; 4]>>,
}

impl Truth {
    #[cfg(test)]
    pub fn covered(&self) -> usize {
        self.pixels.iter().filter(|p| p.is_some()).count()
    }
}

/// Casts the ray of every pixel centre and shades the nearest hit.
pub fn render(scene: &Scene, specular: Specular) -> Truth {
    let [l, r, b, t, near, _far] = scene.frustum;
    let [_, _, w, h] = scene.viewport;
    let c = scene.centre;
    let mut pixels = Vec::with_capacity((w * h) as usize);
    for row in 0..h {
        // PAM rows go top down; GL's window y goes up
        let y = h - 1 - row;
        for x in 0..w {
            // the pixel centre, mapped back through viewport and frustum onto
            // the near plane: the ray from the eye through it
            let xn = (x as f64 + 0.5) / w as f64;
            let yn = (y as f64 + 0.5) / h as f64;
            let d = [l + xn * (r - l), b + yn * (t - b), -near];
            // |s·d − c|² = radius²: the smaller root is the visible side
            let a = dot(d, d);
            let half_b = dot(d, c);
            let disc = half_b * half_b - a * (dot(c, c) - scene.radius * scene.radius);
            if disc < 0.0 {
                pixels.push(None);
                continue;
            }
            let s = (half_b - disc.sqrt()) / a;
            let p = scale(d, s);
            let n = scale(sub(p, c), 1.0 / scene.radius);
            let colour = shade(&scene.lighting, p, n, specular);
            pixels.push(Some(colour.map(to_byte)));
        }
    }
    Truth {
        width: w,
        height: h,
        pixels,
    }
}

/// How far a rendered picture is from the truth, over the pixels both cover.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Error {
    /// Pixels covered in both (the ones compared).
    pub compared: u64,
    /// Covered by the true sphere only: the silhouette ring the facets cut
    /// off (the tessellated sphere lies inside the true one).
    pub truth_only: u64,
    /// Covered by the rendered picture only.
    pub render_only: u64,
    /// Mean absolute difference over the red, green and blue of the
    /// compared pixels, in 1/255 steps.
    pub mean_abs: f64,
    /// The largest channel difference, 0–255.
    pub max: u8,
    /// 10·log10(255² / mean squared difference), dB; infinite when equal.
    pub psnr: f64,
}

/// Compares `rgba` (top row first, 4 bytes a pixel; covered where alpha is
/// 255, the background having alpha 0) with the truth on red, green, blue.
pub fn compare(truth: &Truth, width: u32, height: u32, rgba: &[u8]) -> Result<Error, String> {
    if (width, height) != (truth.width, truth.height) || rgba.len() != (width * height * 4) as usize {
        return Err(format!(
            "the picture is {width}x{height}, the truth {}x{}",
            truth.width, truth.height
        ));
    }
    let mut e = Error::default();
    let (mut sum, mut sum_sq) = (0u64, 0u64);
    for (t, px) in truth.pixels.iter().zip(rgba.chunks_exact(4)) {
        let covered = px[3] == 255;
        match (t, covered) {
            (Some(t), true) => {
                e.compared += 1;
                for k in 0..3 {
                    let d = t[k].abs_diff(px[k]);
                    sum += u64::from(d);
                    sum_sq += u64::from(d) * u64::from(d);
                    e.max = e.max.max(d);
                }
            }
            (Some(_), false) => e.truth_only += 1,
            (None, true) => e.render_only += 1,
            (None, false) => {}
        }
    }
    let channels = (3 * e.compared) as f64;
    if e.compared > 0 {
        e.mean_abs = sum as f64 / channels;
        let mse = sum_sq as f64 / channels;
        e.psnr = if mse == 0.0 {
            f64::INFINITY
        } else {
            10.0 * (255.0f64 * 255.0 / mse).log10()
        };
    } else {
        e.psnr = f64::NAN;
    }
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lighting(lights: Vec<Light>, local_viewer: bool) -> Lighting {
        Lighting {
            global_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer,
            material: Material {
                ambient: [0.5, 0.4, 0.3, 1.0],
                diffuse: [0.6, 0.5, 0.4, 0.75],
                specular: [0.8, 0.8, 0.8, 1.0],
                emission: [0.01, 0.02, 0.03, 1.0],
                shininess: 10.0,
            },
            lights,
        }
    }

    fn directional(x: f64, y: f64, z: f64) -> Light {
        Light {
            position: [x, y, z, 0.0],
            ambient: [0.1, 0.1, 0.1, 1.0],
            diffuse: [1.0, 1.0, 1.0, 1.0],
            specular: [1.0, 1.0, 1.0, 1.0],
            attenuation: [1.0, 0.0, 0.0],
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn head_on_light_gives_every_term_in_full() {
        // light, normal and (infinite) viewer all along +z: n·l = n·h = 1
        let l = lighting(vec![directional(0.0, 0.0, 5.0)], false);
        let c = shade(&l, [0.3, -0.2, -4.0], [0.0, 0.0, 1.0], Specular::Blinn);
        // e + a_m·0.2 + a_m·0.1 + d_m + s_m
        assert!(close(c[0], 0.01 + 0.5 * 0.2 + 0.5 * 0.1 + 0.6 + 0.8), "{c:?}");
        assert!(close(c[2], 0.03 + 0.3 * 0.3 + 0.4 + 0.8), "{c:?}");
        assert_eq!(c[3], 0.75, "alpha is the diffuse alpha");
        // the Phong term agrees when l = v = n
        assert_eq!(shade(&l, [0.3, -0.2, -4.0], [0.0, 0.0, 1.0], Specular::Phong), c);
    }

    #[test]
    fn blinn_and_phong_differ_by_their_angles() {
        // light at 45° from the normal, viewer along the normal: the halfway
        // vector is 22.5° from n, the reflection 45° from v
        let l = lighting(vec![directional(1.0, 0.0, 1.0)], false);
        let mut no_ambient = l.clone();
        no_ambient.global_ambient = [0.0; 4];
        no_ambient.material.emission = [0.0; 4];
        no_ambient.lights[0].ambient = [0.0; 4];
        let n = [0.0, 0.0, 1.0];
        let diffuse = 0.6 * 0.5f64.sqrt();
        let blinn = shade(&no_ambient, [0.0, 0.0, -3.0], n, Specular::Blinn)[0];
        let phong = shade(&no_ambient, [0.0, 0.0, -3.0], n, Specular::Phong)[0];
        assert!(
            close(blinn, diffuse + 0.8 * (22.5f64.to_radians().cos()).powi(10)),
            "{blinn}"
        );
        assert!(
            close(phong, diffuse + 0.8 * (45f64.to_radians().cos()).powi(10)),
            "{phong}"
        );
        // facing away from the light: no diffuse, no specular at all
        let away = shade(&no_ambient, [0.0, 0.0, -3.0], [-1.0, 0.0, 0.0], Specular::Blinn);
        assert_eq!(&away[..3], &[0.0, 0.0, 0.0]);
    }

    #[test]
    fn positional_lights_attenuate_and_the_local_viewer_looks_from_the_origin() {
        let mut lamp = directional(0.0, 0.0, 0.0);
        lamp.position = [0.0, 0.0, 4.0, 2.0]; // at (0, 0, 2)
        lamp.ambient = [0.0; 4];
        lamp.attenuation = [1.0, 0.5, 0.25];
        let mut l = lighting(vec![lamp], true);
        l.global_ambient = [0.0; 4];
        l.material.emission = [0.0; 4];
        // at (0, 0, -2): 4 from the lamp, att = 1/(1 + 2 + 4); l = v = n
        let c = shade(&l, [0.0, 0.0, -2.0], [0.0, 0.0, 1.0], Specular::Blinn);
        assert!(close(c[0], (0.6 + 0.8) / 7.0), "{c:?}");
        // off axis, the local viewer's v differs from (0, 0, 1): the
        // highlight is where n bisects the directions to lamp and eye
        let p = [1.0, 0.0, -2.0];
        let n = unit(add(unit(sub([0.0, 0.0, 2.0], p)), unit(scale(p, -1.0))));
        let at_peak = shade(&l, p, n, Specular::Blinn)[0];
        let d = length(sub([0.0, 0.0, 2.0], p));
        let att = 1.0 / (1.0 + 0.5 * d + 0.25 * d * d);
        let diffuse = dot(n, unit(sub([0.0, 0.0, 2.0], p))) * 0.6;
        assert!(close(at_peak, att * (diffuse + 0.8)), "{at_peak}");
    }

    #[test]
    fn bytes_round_and_clamp() {
        assert_eq!(to_byte(-0.5), 0);
        assert_eq!(to_byte(2.0), 255);
        assert_eq!(to_byte(0.5), 128); // 127.5 rounds up
        assert_eq!(to_byte(100.4 / 255.0), 100);
        assert_eq!(to_byte(100.6 / 255.0), 101);
    }

    const PARAMS: &str = "# scene lit_sphere 512x512\n\
        # param frustum -0.41421356237309503 0.41421356237309503 -0.41421356237309503 0.41421356237309503 1 10\n\
        # param viewport 0 0 512 512\n\
        # param sphere 0 0 -3.2000000000000002 1\n\
        # param global_ambient 0.1 0.1 0.12 1\n\
        # param local_viewer 1\n\
        # param material_ambient 0.3 0.25 0.2 1\n\
        # param material_diffuse 0.75 0.6 0.45 1\n\
        # param material_specular 0.7 0.7 0.7 1\n\
        # param material_emission 0 0 0 1\n\
        # param material_shininess 40\n\
        # param light0_position -1 1 1.5 0\n\
        # param light0_ambient 0 0 0 1\n\
        # param light0_diffuse 0.55 0.5 0.45 1\n\
        # param light0_specular 0.6 0.6 0.6 1\n\
        # param light0_attenuation 1 0 0\n\
        frame 1 4.2 4.1\n";

    #[test]
    fn the_scene_is_read_from_the_param_lines() {
        let s = parse_scene(PARAMS).unwrap();
        assert_eq!(s.viewport, [0, 0, 512, 512]);
        assert_eq!(s.centre, [0.0, 0.0, -3.2]);
        assert_eq!(s.lighting.lights.len(), 1);
        assert_eq!(s.lighting.lights[0].position, [-1.0, 1.0, 1.5, 0.0]);
        assert!(s.lighting.local_viewer);
        assert_eq!(s.lighting.material.shininess, 40.0);
        let e = parse_scene(&PARAMS.replace("# param sphere 0 0 -3.2000000000000002 1\n", "")).unwrap_err();
        assert!(e.contains("sphere"), "{e}");
        let e = parse_scene(&PARAMS.replace("light0_diffuse 0.55 0.5 0.45 1", "light0_diffuse 1 2")).unwrap_err();
        assert!(e.contains("light0_diffuse"), "{e}");
    }

    #[test]
    fn the_true_sphere_covers_its_projected_disc() {
        let s = parse_scene(PARAMS).unwrap();
        let t = render(&s, Specular::Blinn);
        assert_eq!(t.pixels.len(), 512 * 512);
        // seen from 3.2 away, the unit sphere's outline is a cone of half
        // angle asin(1/3.2); on the screen a circle of radius
        // tan(asin(1/3.2)) / tan(22.5°) · 256 pixels
        let radius = (1.0f64 / 3.2).asin().tan() / (22.5f64.to_radians()).tan() * 256.0;
        let disc = std::f64::consts::PI * radius * radius;
        let covered = t.covered() as f64;
        assert!((covered / disc - 1.0).abs() < 0.005, "{covered} pixels, disc {disc}");
        // the corners are empty, the centre is lit; the lit side (the light
        // is up and to the left) is brighter than the other
        assert!(t.pixels[0].is_none() && t.pixels[512 * 512 - 1].is_none());
        let at = |x: usize, y: usize| t.pixels[y * 512 + x].unwrap();
        assert_eq!(at(256, 256)[3], 255);
        let (lit, dark) = (at(180, 180), at(330, 330));
        assert!(lit[0] > dark[0] + 50, "{lit:?} {dark:?}");
        // compared with itself: no error, nothing excluded
        let rgba: Vec<u8> = t.pixels.iter().flat_map(|p| p.unwrap_or([0, 0, 0, 0])).collect();
        let e = compare(&t, 512, 512, &rgba).unwrap();
        assert_eq!(
            (e.compared, e.truth_only, e.render_only, e.max),
            (t.covered() as u64, 0, 0, 0)
        );
        assert!(e.psnr.is_infinite());
        // one pixel off by 10 in red, one covered only by the truth
        let mut other = rgba.clone();
        let i = (256 * 512 + 256) * 4;
        other[i] = other[i].wrapping_add(10);
        let j = (256 * 512 + 60) * 4;
        assert_eq!(other[j + 3], 255, "pixel (60, 256) is on the sphere");
        other[j + 3] = 0;
        let e = compare(&t, 512, 512, &other).unwrap();
        assert_eq!((e.truth_only, e.max), (1, 10));
        assert!(close(e.mean_abs, 10.0 / (3.0 * e.compared as f64)));
        assert!(compare(&t, 4, 4, &[0; 64]).is_err());
    }
}
