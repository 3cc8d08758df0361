//! The RefColor output curve (METHOD.md §1.4, §0 "Eq. 6"): c_surf = clip(γ(c_d + c_s), 0, 1), with the grey specular
//! c_s replicated to RGB; forward and backward.

use scene::colour::{linear_to_srgb, linear_to_srgb_derivative};

/// The colour space the surface colour is compared in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SurfaceCurve {
    /// clip(γ(c_d + c_s), 0, 1): training images in sRGB (METHOD.md §1.4).
    Srgb,
    /// clip(c_d + c_s, 0, 1): training images in linear light (METHOD.md §5 item 3).
    Linear,
}

impl From<scene::image::ColourSpace> for SurfaceCurve {
    /// The curve of images in `space`: the one conversion between an image's colour space and the space its
    /// losses are taken in.
    fn from(space: scene::image::ColourSpace) -> Self {
        match space {
            scene::image::ColourSpace::Srgb => Self::Srgb,
            scene::image::ColourSpace::Linear => Self::Linear,
        }
    }
}

impl SurfaceCurve {
    /// The clipped curve and its derivative at a linear value (0 where the clip is active; the clip passes its
    /// boundaries, as the reference's clamp does). Stage 3 applies it to its rendered radiance (METHOD.md §3.5).
    #[inline]
    pub fn eval(self, x: f32) -> (f32, f32) {
        let (y, dy) = match self {
            Self::Srgb => (linear_to_srgb(x), linear_to_srgb_derivative(x)),
            Self::Linear => (x, 1.0),
        };
        if (0.0..=1.0).contains(&y) {
            (y, dy)
        } else {
            (y.clamp(0.0, 1.0), 0.0)
        }
    }
}

/// clip(γ(x), 0, 1) of one linear value: the diffuse and specular images shown beside the renders (METHOD.md §1.4).
pub fn display_srgb(x: f32) -> f32 {
    SurfaceCurve::Srgb.eval(x).0
}

/// Pixel colours of rays composited in linear light (`stage1.colour.linear_volume`): clip(γ(C), 0, 1) per channel
/// through `curve`, in place, keeping each value's slope dγ/dC in `slope` for [`pixel_curve_backward`].
pub fn pixel_curve_forward(
    curve: SurfaceCurve,
    colour: &mut [[f32; 3]],
    slope: &mut Vec<[f32; 3]>,
) {
    slope.clear();
    slope.extend(colour.iter_mut().map(|c| {
        let mut d = [0.0; 3];
        for (v, dv) in c.iter_mut().zip(&mut d) {
            (*v, *dv) = curve.eval(*v);
        }
        d
    }));
}

/// Backward of [`pixel_curve_forward`]: dL/dC = dL/dγ · dγ/dC, in place.
pub fn pixel_curve_backward(slope: &[[f32; 3]], d_colour: &mut [[f32; 3]]) {
    for (d, k) in d_colour.iter_mut().zip(slope) {
        for ch in 0..3 {
            d[ch] *= k[ch];
        }
    }
}

/// Surface colour of every point from its linear diffuse colour (3) and grey specular value (1).
pub fn surface_colour_forward(
    curve: SurfaceCurve,
    diffuse: &[[f32; 3]],
    specular: &[f32],
    out: &mut [[f32; 3]],
) {
    for ((o, d), &s) in out.iter_mut().zip(diffuse).zip(specular) {
        *o = [0, 1, 2].map(|ch| curve.eval(d[ch] + s).0);
    }
}

/// Backward of [`surface_colour_forward`]: dL/dc_d per channel and dL/dc_s summed over the channels it feeds
/// (accumulated).
pub fn surface_colour_backward(
    curve: SurfaceCurve,
    diffuse: &[[f32; 3]],
    specular: &[f32],
    d_out: &[[f32; 3]],
    d_diffuse: &mut [[f32; 3]],
    d_specular: &mut [f32],
) {
    for ((((d, &s), g), dd), ds) in diffuse
        .iter()
        .zip(specular)
        .zip(d_out)
        .zip(d_diffuse.iter_mut())
        .zip(d_specular.iter_mut())
    {
        for ch in 0..3 {
            let slope = curve.eval(d[ch] + s).1 * g[ch];
            dd[ch] += slope;
            *ds += slope;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::math::testing::{assert_close, central_difference};

    #[test]
    fn surface_colour_backward_matches_finite_differences_away_from_the_kinks() {
        // Sums on the linear segment, the power segment, and in both clips.
        let diffuse = [[0.001, 0.2, 0.5], [0.9, 0.3, 0.05]];
        let specular = [0.0005, 0.4];
        let d_out = [[0.5, -1.0, 2.0], [1.0, 0.7, -0.3]];
        for curve in [SurfaceCurve::Srgb, SurfaceCurve::Linear] {
            let (mut dd, mut ds) = ([[0.0; 3]; 2], [0.0; 2]);
            surface_colour_backward(curve, &diffuse, &specular, &d_out, &mut dd, &mut ds);
            let loss = |diffuse: &[[f32; 3]], specular: &[f32]| {
                let mut out = [[0.0; 3]; 2];
                surface_colour_forward(curve, diffuse, specular, &mut out);
                (0..2)
                    .flat_map(|r| (0..3).map(move |c| (r, c)))
                    .map(|(r, c)| d_out[r][c] as f64 * out[r][c] as f64)
                    .sum()
            };
            // f32 curve: a step of 1e-4 keeps round-off below the tolerance and stays off the kinks.
            let h = 1e-4;
            for r in 0..2 {
                for c in 0..3 {
                    let fd = central_difference(
                        |x| {
                            let mut d = diffuse;
                            d[r][c] = x as f32;
                            loss(&d, &specular)
                        },
                        diffuse[r][c] as f64,
                        h,
                    );
                    assert_close(
                        dd[r][c] as f64,
                        fd,
                        2e-3,
                        &format!("{curve:?} dL/dc_d[{r}][{c}]"),
                    );
                }
                let fd = central_difference(
                    |x| {
                        let mut s = specular;
                        s[r] = x as f32;
                        loss(&diffuse, &s)
                    },
                    specular[r] as f64,
                    h,
                );
                assert_close(ds[r] as f64, fd, 2e-3, &format!("{curve:?} dL/dc_s[{r}]"));
            }
            // Second point: d + s = 1.3 is clipped in both curves, so that channel passes no gradient.
            assert_eq!(dd[1][0], 0.0);
        }
        assert_eq!(display_srgb(2.0), 1.0);
        assert_eq!(display_srgb(-0.5), 0.0);
        assert!((display_srgb(0.5) - linear_to_srgb(0.5)).abs() < 1e-7);
    }

    #[test]
    fn pixel_curve_backward_matches_finite_differences() {
        // The linear knee's segment, the power segment, and a clipped value; the curve acts per value, so each
        // value's slope against a central difference is the whole gradient check.
        let linear = [[0.002, 0.15, 0.6], [0.9, 0.03, 1.2]];
        let mut encoded = linear;
        let mut slope = Vec::new();
        pixel_curve_forward(SurfaceCurve::Srgb, &mut encoded, &mut slope);
        assert!((encoded[0][2] - linear_to_srgb(0.6)).abs() < 1e-7);
        assert_eq!(encoded[1][2], 1.0);
        let values = linear.iter().flatten().zip(slope.iter().flatten());
        for (i, (&x, &k)) in values.enumerate() {
            let curve = |x: f64| SurfaceCurve::Srgb.eval(x as f32).0 as f64;
            let fd = central_difference(curve, x as f64, 1e-4);
            assert_close(k as f64, fd, 2e-3, &format!("dγ/dC of value {i}"));
        }
        let d_out = [[0.5, -1.0, 2.0], [1.0, 0.7, -0.3]];
        let mut d = d_out;
        pixel_curve_backward(&slope, &mut d);
        for ((g, o), k) in d
            .iter()
            .flatten()
            .zip(d_out.iter().flatten())
            .zip(slope.iter().flatten())
        {
            assert_eq!(*g, o * k);
        }
    }
}
