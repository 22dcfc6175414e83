//! The paper's complete test (Section VI: GJK on the primitive wrenches of
//! 32-sided pyramids), reproduced as a baseline: the same GJK engine as the
//! exact test, with the support map taken over the `facets` edges of a
//! pyramid inscribed in each friction cone.
//!
//! Edge `k` of contact `i` is `cos θ·n̂ + sin θ·(cos φ_k a + sin φ_k b)`,
//! `φ_k = 2πk/m`, with `(a, b)` an orthonormal tangent basis: on the cone's
//! boundary (up to f32 rounding, about 1e-7 rad), so the pyramid is inside
//! the cone. The angles come from a table of `cos 2π/m`, `sin 2π/m` and an
//! f64 rotation recurrence, computed once per call (no trigonometry).

use super::space::{dot6, lower_or_nan, SupportMap, Vec6};
use super::wrench::{WrenchDisk, WrenchDisks};
use crate::error::Error;
use crate::math::Vec3;

/// Smallest and largest facet counts accepted.
pub const FACETS: core::ops::RangeInclusive<u32> = 3..=64;

/// `(cos 2π/m, sin 2π/m)` for `m = 3..=64`.
#[allow(clippy::approx_constant, clippy::excessive_precision)]
const ROTATION: [(f64, f64); 62] = [
    (-0.4999999999999998, 0.8660254037844387),
    (6.123233995736766e-17, 1.0),
    (0.30901699437494745, 0.9510565162951535),
    (0.5000000000000001, 0.8660254037844386),
    (0.6234898018587336, 0.7818314824680298),
    (0.7071067811865476, 0.7071067811865475),
    (0.766044443118978, 0.6427876096865393),
    (0.8090169943749475, 0.5877852522924731),
    (0.8412535328311812, 0.5406408174555976),
    (0.8660254037844387, 0.49999999999999994),
    (0.8854560256532099, 0.4647231720437685),
    (0.9009688679024191, 0.4338837391175581),
    (0.9135454576426009, 0.40673664307580015),
    (0.9238795325112867, 0.3826834323650898),
    (0.9324722294043558, 0.3612416661871529),
    (0.9396926207859084, 0.3420201433256687),
    (0.9458172417006346, 0.32469946920468346),
    (0.9510565162951535, 0.3090169943749474),
    (0.9555728057861407, 0.2947551744109042),
    (0.9594929736144974, 0.28173255684142967),
    (0.9629172873477992, 0.2697967711570243),
    (0.9659258262890683, 0.25881904510252074),
    (0.9685831611286311, 0.2486898871648548),
    (0.970941817426052, 0.23931566428755774),
    (0.9730448705798238, 0.23061587074244017),
    (0.9749279121818236, 0.2225209339563144),
    (0.9766205557100867, 0.21497044021102407),
    (0.9781476007338057, 0.20791169081775931),
    (0.9795299412524945, 0.20129852008866006),
    (0.9807852804032304, 0.19509032201612825),
    (0.9819286972627067, 0.1892512443604102),
    (0.9829730996839018, 0.18374951781657034),
    (0.9839295885986297, 0.17855689479863665),
    (0.984807753012208, 0.17364817766693033),
    (0.9856159103477085, 0.16900082032184907),
    (0.9863613034027223, 0.1645945902807339),
    (0.9870502626379128, 0.16041128085776024),
    (0.9876883405951378, 0.15643446504023087),
    (0.9882804237803485, 0.1526492842188745),
    (0.9888308262251285, 0.14904226617617444),
    (0.9893433680751103, 0.14560116773500487),
    (0.9898214418809327, 0.14231483827328514),
    (0.9902680687415704, 0.13917310096006544),
    (0.9906859460363308, 0.1361666490962466),
    (0.9910774881547801, 0.13328695537377883),
    (0.9914448613738104, 0.13052619222005157),
    (0.9917900138232462, 0.127877161684506),
    (0.9921147013144779, 0.12533323356430426),
    (0.9924205096719357, 0.12288829066471411),
    (0.992708874098054, 0.12053668025532305),
    (0.9929810960135169, 0.1182731709213658),
    (0.993238357741943, 0.11609291412523023),
    (0.9934817353485502, 0.11399140989054062),
    (0.9937122098932426, 0.11196447610330786),
    (0.9939306773179495, 0.1100082209940793),
    (0.9941379571543596, 0.10811901842394177),
    (0.9943348002101371, 0.1062934856473654),
    (0.9945218953682733, 0.10452846326765346),
    (0.9946998756145891, 0.1028209971373604),
    (0.9948693233918952, 0.10116832198743217),
    (0.9950307753654014, 0.09956784659581666),
    (0.9951847266721969, 0.0980171403295606),
];

/// The unit circle sampled at `m` points: `(cos φ_k, sin φ_k)`.
fn circle(m: u32) -> Result<[(f32, f32); 64], Error> {
    let index = m.checked_sub(3).ok_or(Error::InvalidFacets { facets: m })? as usize;
    let &(c1, s1) = ROTATION
        .get(index)
        .ok_or(Error::InvalidFacets { facets: m })?;
    let mut out = [(0.0f32, 0.0f32); 64];
    let (mut c, mut s) = (1.0f64, 0.0f64);
    for slot in out.iter_mut().take(m as usize) {
        *slot = (c as f32, s as f32);
        let next_c = c * c1 - s * s1;
        s = s * c1 + c * s1;
        c = next_c;
    }
    Ok(out)
}

/// An orthonormal pair spanning the plane orthogonal to unit `n`.
fn tangent_basis(n: Vec3) -> (Vec3, Vec3) {
    let (ax, ay, az) = (n.x.abs(), n.y.abs(), n.z.abs());
    let pick = if ax <= ay && ax <= az {
        Vec3::new(1.0, 0.0, 0.0)
    } else if ay <= az {
        Vec3::new(0.0, 1.0, 0.0)
    } else {
        Vec3::new(0.0, 0.0, 1.0)
    };
    let a = n.cross(pick).normalized().unwrap_or(pick);
    (a, n.cross(a))
}

/// One contact's inscribed pyramid.
#[derive(Clone, Copy, Debug)]
struct Pyramid {
    disk: WrenchDisk,
    a: Vec3,
    b: Vec3,
}

/// The four inscribed pyramids of a grasp, as a GJK support map.
#[derive(Clone, Copy, Debug)]
pub struct Pyramids {
    /// The exact disks the pyramids are inscribed in (and their centroid
    /// frame).
    pub disks: WrenchDisks,
    pyramids: [Pyramid; 4],
    circle: [(f32, f32); 64],
    facets: usize,
}

impl Pyramids {
    /// Validates the grasp and the facet count and builds the pyramids.
    pub fn of_grasp(grasp: &crate::contact::Grasp, facets: u32) -> Result<Pyramids, Error> {
        if !FACETS.contains(&facets) {
            return Err(Error::InvalidFacets { facets });
        }
        let disks = WrenchDisks::of_grasp(grasp)?;
        let circle = circle(facets)?;
        let pyramids = disks.disks.map(|disk| {
            let (a, b) = tangent_basis(disk.cone.axis);
            Pyramid { disk, a, b }
        });
        Ok(Pyramids {
            disks,
            pyramids,
            circle,
            facets: facets as usize,
        })
    }

    /// The edge of pyramid `p` at sample `(c, s)` of the circle.
    #[inline]
    fn edge(p: &Pyramid, (c, s): (f32, f32)) -> Vec3 {
        let cone = &p.disk.cone;
        cone.axis * cone.cos_half_angle + (p.a * c + p.b * s) * cone.sin_half_angle
    }
}

impl SupportMap for Pyramids {
    fn lowest_point(&self, x: &Vec6) -> Vec6 {
        let mut best = [0.0f32; 6];
        let mut best_value = f32::INFINITY;
        for p in &self.pyramids {
            let g = p.disk.force_direction(x);
            let (ga, gb) = (g.dot(p.a), g.dot(p.b));
            // The lowest edge minimises the tangential part `c·ga + s·gb`.
            let mut lowest = (1.0f32, 0.0f32);
            let mut lowest_value = f32::INFINITY;
            for &(c, s) in self.circle.iter().take(self.facets) {
                let v = c * ga + s * gb;
                if lower_or_nan(v, lowest_value) {
                    lowest = (c, s);
                    lowest_value = v;
                }
            }
            let w = p.disk.wrench(Pyramids::edge(p, lowest));
            let v = dot6(x, &w);
            if lower_or_nan(v, best_value) {
                best = w;
                best_value = v;
            }
        }
        best
    }

    fn start_point(&self) -> Vec6 {
        self.disks.disks[0].centre()
    }
}
