//! The position encoding shared by every field that reads x through a network: the SDF (METHOD.md §1.1), the two
//! stage-2 fields (§2.1) and the material field (§3.2).
//!
//! enc(x) is either `[x, h(x)]` — the raw position followed by the multiresolution hash-grid features — or the
//! frequency encoding γ_L(x), which starts with x itself. Either way the first three channels are x, which the
//! SDF's geometric initialisation relies on. As in tiny-cuda-nn's network-with-input-encoding, the encoding writes
//! straight into the rows its network reads (columns `0..output_dim` of rows `width` wide, the rest left to the
//! caller: the direction encoding, say) and takes its gradient back from the same columns, so a field is the
//! encoding and its MLP with no copies between them.

use nn::param::ParamSplit;
use nn::{
    FrequencyEncoding, HashGrid, HashGridWorkspace, Mlp, MlpWorkspace, NnError, Parameter, Real,
    RowLayout,
};
use rand::Rng;

use crate::config::{EncodingKind, HashGridSpec};

/// Raw position channels ahead of the hash-grid features.
pub const RAW_DIMS: usize = 3;

/// enc(x): `[x, h(x)]` or γ_L(x).
#[derive(Clone, Debug)]
pub struct PositionEncoding {
    kind: Kind,
}

#[derive(Clone, Debug)]
enum Kind {
    /// The hash grid and the index of its table in the parameter list.
    Hash {
        grid: HashGrid,
        table: usize,
    },
    Frequency(FrequencyEncoding),
}

/// How a field's configuration spells its position encoding.
#[derive(Clone, Copy, Debug)]
pub struct PositionEncodingSpec {
    /// Hash grid or frequencies.
    pub kind: EncodingKind,
    /// L of γ_L(x), for the frequency encoding.
    pub frequency_levels: usize,
    /// The grid, for the hash encoding.
    pub hash: HashGridSpec,
}

/// One parameter's values, gradient and touched-row flags in scalar type T (an [`nn::param::ParamSplit`] for f32;
/// the f64 gradient tests hold their own).
pub struct TensorRefs<'a, T> {
    /// Values (read).
    pub data: &'a [T],
    /// Gradient (accumulated into).
    pub grad: &'a mut [T],
    /// Touched-row flags of the sparse Adam.
    pub touched: Option<&'a mut [u8]>,
}

impl PositionEncodingSpec {
    /// The spec from a field configuration's three keys.
    pub fn new(kind: EncodingKind, frequency_levels: usize, hash: HashGridSpec) -> Self {
        Self {
            kind,
            frequency_levels,
            hash,
        }
    }
}

impl<'a> From<ParamSplit<'a>> for TensorRefs<'a, f32> {
    fn from(split: ParamSplit<'a>) -> Self {
        Self {
            data: split.data,
            grad: split.grad,
            touched: split.touched,
        }
    }
}

/// Buffers of one encoding pass, reused across steps.
#[derive(Debug, Default)]
pub struct PositionWorkspace<T> {
    grid: HashGridWorkspace<T>,
    /// γ_L(x) packed, when the rows it goes into are wider than it.
    frequency: Vec<T>,
}

impl PositionEncoding {
    /// Builds the encoding; the hash encoding appends its freshly initialised table to `params` as `table_name`,
    /// learning at `grid_lr`.
    pub fn new(
        spec: PositionEncodingSpec,
        table_name: &str,
        grid_lr: f32,
        params: &mut Vec<Parameter>,
        rng: &mut impl Rng,
    ) -> Result<Self, NnError> {
        let kind = match spec.kind {
            EncodingKind::Hash => {
                let grid = spec.hash.build()?;
                params.push(Parameter::sparse_rows(
                    table_name,
                    grid.init_table(rng),
                    grid.tensor_views(),
                    grid_lr,
                    spec.hash.features,
                ));
                Kind::Hash {
                    grid,
                    table: params.len() - 1,
                }
            }
            EncodingKind::Frequency => {
                Kind::Frequency(FrequencyEncoding::new(3, spec.frequency_levels)?)
            }
        };
        Ok(Self { kind })
    }

    /// Width of enc(x).
    pub fn output_dim(&self) -> usize {
        match &self.kind {
            Kind::Hash { grid, .. } => RAW_DIMS + grid.output_dim(),
            Kind::Frequency(enc) => enc.output_dim(),
        }
    }

    /// The index of the hash table in the parameter list (`None` for γ_L, which has no parameters).
    pub fn table(&self) -> Option<usize> {
        match &self.kind {
            Kind::Hash { table, .. } => Some(*table),
            Kind::Frequency(_) => None,
        }
    }

    /// Whether backward has anything to train, so the network must hand back its input gradient.
    pub fn has_parameters(&self) -> bool {
        self.table().is_some()
    }

    /// The table's values in `params` (empty for γ_L).
    pub fn table_data<'a>(&self, params: &'a [Parameter]) -> &'a [f32] {
        self.table().map_or(&[], |t| params[t].data.as_slice())
    }

    /// Activates the first `levels` hash levels, clamped to the grid's (no effect for γ_L).
    pub fn set_active_levels(&mut self, levels: usize) {
        if let Kind::Hash { grid, .. } = &mut self.kind {
            grid.set_active_levels(levels.min(grid.config().levels));
        }
    }

    /// The cell edge of the finest active hash level (`None` for γ_L, which has no cells).
    pub fn finest_active_cell_size(&self) -> Option<f64> {
        match &self.kind {
            Kind::Hash { grid, .. } => Some(grid.finest_active_cell_size()),
            Kind::Frequency(_) => None,
        }
    }

    /// Writes enc(x) of the `n × 3` positions `x` into columns `0..output_dim` of the `width`-wide `rows`, with
    /// the hash table's values `table` (ignored by γ_L).
    pub fn forward_into_rows<T: Real>(
        &self,
        table: &[T],
        x: &[T],
        rows: &mut [T],
        width: usize,
        ws: &mut PositionWorkspace<T>,
    ) {
        let dim = self.output_dim();
        match &self.kind {
            Kind::Hash { grid, .. } => {
                let layout = RowLayout {
                    stride: width,
                    offset: RAW_DIMS,
                };
                grid.forward_into_rows(table, x, rows, layout, &mut ws.grid);
                for (row, p) in rows.chunks_exact_mut(width).zip(x.chunks_exact(3)) {
                    row[..RAW_DIMS].copy_from_slice(p);
                }
            }
            Kind::Frequency(enc) if width == dim => enc.forward(x, rows),
            Kind::Frequency(enc) => {
                ws.frequency.resize(x.len() / 3 * dim, T::ZERO);
                enc.forward(x, &mut ws.frequency);
                for (row, e) in rows
                    .chunks_exact_mut(width)
                    .zip(ws.frequency.chunks_exact(dim))
                {
                    row[..dim].copy_from_slice(e);
                }
            }
        }
    }

    /// Back-propagates the gradient in columns `0..output_dim` of the `width`-wide `d_rows` through the last
    /// [`Self::forward_into_rows`] on the same `x` into the hash table (x itself gets none: fields that need ∂/∂x
    /// take finite differences). γ_L has no parameters and nothing to do.
    pub fn backward_from_rows<T: Real>(
        &self,
        table: &mut TensorRefs<'_, T>,
        x: &[T],
        d_rows: &[T],
        width: usize,
        ws: &mut PositionWorkspace<T>,
    ) {
        if let Kind::Hash { grid, .. } = &self.kind {
            let layout = RowLayout {
                stride: width,
                offset: RAW_DIMS,
            };
            grid.backward_from_rows(
                table.data,
                x,
                d_rows,
                layout,
                table.grad,
                table.touched.as_deref_mut(),
                None,
                &mut ws.grid,
            );
        }
    }
}

/// enc(x) and the MLP it feeds, as one piece (tiny-cuda-nn's network with input encoding): the encoding writes into
/// the MLP's input rows and takes its gradient back from them. The SDF and the stage-2 fields are one each.
#[derive(Clone, Debug)]
pub struct EncodedMlp {
    position: PositionEncoding,
    mlp: Mlp,
    mlp_param: usize,
}

/// Buffers of one [`EncodedMlp`] pass, reused across steps.
#[derive(Debug, Default)]
pub struct EncodedMlpWorkspace {
    rows: Vec<f32>,
    d_rows: Vec<f32>,
    mlp: MlpWorkspace<f32>,
    position: PositionWorkspace<f32>,
}

impl EncodedMlpWorkspace {
    /// The MLP's input rows of the last encode, for the columns the caller fills after enc(x).
    pub fn rows_mut(&mut self) -> &mut [f32] {
        &mut self.rows
    }
}

impl EncodedMlp {
    /// Appends the MLP's initial `weights` to `params` as `NAME.mlp`, after the encoding's table.
    pub fn new(
        position: PositionEncoding,
        mlp: Mlp,
        weights: Vec<f32>,
        name: &str,
        lr: f32,
        params: &mut Vec<Parameter>,
    ) -> Self {
        let views = mlp.tensor_views();
        params.push(Parameter::dense(format!("{name}.mlp"), weights, views, lr));
        Self {
            position,
            mlp,
            mlp_param: params.len() - 1,
        }
    }

    /// The position encoding.
    pub fn position(&self) -> &PositionEncoding {
        &self.position
    }

    /// The position encoding, to change its active levels.
    pub fn position_mut(&mut self) -> &mut PositionEncoding {
        &mut self.position
    }

    /// Sizes the workspace's rows to `width` columns for the `n × 3` positions `x` and writes enc(x) into their
    /// first columns.
    pub fn encode(
        &self,
        params: &[Parameter],
        x: &[f32],
        width: usize,
        ws: &mut EncodedMlpWorkspace,
    ) {
        ws.rows.resize(x.len() / 3 * width, 0.0);
        let table = self.position.table_data(params);
        self.position
            .forward_into_rows(table, x, &mut ws.rows, width, &mut ws.position);
    }

    /// The MLP on the rows of the last [`Self::encode`] into `out`.
    pub fn forward_rows(
        &self,
        params: &[Parameter],
        out: &mut [f32],
        ws: &mut EncodedMlpWorkspace,
    ) {
        self.mlp
            .forward(&params[self.mlp_param].data, &ws.rows, out, &mut ws.mlp);
    }

    /// MLP(enc(x)) of the `n × 3` positions `x` into `out`, when enc(x) is the MLP's whole input.
    pub fn forward(
        &self,
        params: &[Parameter],
        x: &[f32],
        out: &mut [f32],
        ws: &mut EncodedMlpWorkspace,
    ) {
        self.encode(params, x, self.mlp.input_dim(), ws);
        self.forward_rows(params, out, ws);
    }

    /// [`Mlp::forward_pairs`] of the last [`Self::encode`]'s rows (`split` wide) against the rows of `second`.
    pub fn forward_pairs(
        &self,
        params: &[Parameter],
        second: &[f32],
        split: usize,
        keep: &[bool],
        out: &mut [f32],
        ws: &mut EncodedMlpWorkspace,
    ) {
        self.mlp.forward_pairs(
            &params[self.mlp_param].data,
            &ws.rows,
            second,
            split,
            keep,
            out,
            &mut ws.mlp,
        );
    }

    /// Back-propagates `d_out` through the last forward on the same `x`: the MLP, then the encoding's table (x gets
    /// no gradient).
    pub fn backward(
        &self,
        params: &mut [Parameter],
        x: &[f32],
        d_out: &[f32],
        ws: &mut EncodedMlpWorkspace,
    ) {
        let width = self.mlp.input_dim();
        let n = x.len() / 3;
        let trainable = self.position.has_parameters();
        ws.d_rows.resize(if trainable { n * width } else { 0 }, 0.0);
        {
            let p = params[self.mlp_param].split();
            let d_in = trainable.then_some(ws.d_rows.as_mut_slice());
            self.mlp
                .backward(p.data, &ws.rows, d_out, p.grad, d_in, &mut ws.mlp);
        }
        if let Some(table) = self.position.table() {
            let mut table = params[table].split().into();
            self.position
                .backward_from_rows(&mut table, x, &ws.d_rows, width, &mut ws.position);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn spec(kind: EncodingKind, hash: HashGridSpec) -> PositionEncodingSpec {
        PositionEncodingSpec::new(kind, 4, hash)
    }

    fn small_grid() -> HashGridSpec {
        HashGridSpec {
            levels: 4,
            features: 2,
            log2_table: 10,
            base_resolution: 4,
            finest_resolution: 32,
        }
    }

    #[test]
    fn both_encodings_start_with_x_and_leave_the_other_columns_alone() {
        let grid = small_grid();
        let x = [0.1f32, -0.2, 0.3, 0.45, 0.05, -0.6];
        for kind in [EncodingKind::Hash, EncodingKind::Frequency] {
            let mut params = Vec::new();
            let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
            let enc =
                PositionEncoding::new(spec(kind, grid), "t", 1e-2, &mut params, &mut rng).unwrap();
            let dim = enc.output_dim();
            let width = dim + 2;
            let mut rows = vec![7.0f32; 2 * width];
            let table = enc.table_data(&params);
            enc.forward_into_rows(
                table,
                &x,
                &mut rows,
                width,
                &mut PositionWorkspace::default(),
            );
            for (row, p) in rows.chunks_exact(width).zip(x.chunks_exact(3)) {
                assert_eq!(&row[..3], p, "{kind:?}: the first channels are x");
                assert_eq!(
                    &row[dim..],
                    &[7.0, 7.0],
                    "{kind:?}: the extra columns are kept"
                );
            }
            // Packed rows give the same values as wide ones.
            let mut packed = vec![0.0f32; 2 * dim];
            enc.forward_into_rows(
                table,
                &x,
                &mut packed,
                dim,
                &mut PositionWorkspace::default(),
            );
            for (wide, tight) in rows.chunks_exact(width).zip(packed.chunks_exact(dim)) {
                assert_eq!(&wide[..dim], tight);
            }
            assert_eq!(enc.has_parameters(), kind == EncodingKind::Hash);
        }
    }

    #[test]
    fn the_table_gradient_matches_finite_differences() {
        let grid = small_grid();
        let mut params = Vec::new();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
        let enc = PositionEncoding::new(
            spec(EncodingKind::Hash, grid),
            "t",
            1e-2,
            &mut params,
            &mut rng,
        )
        .unwrap();
        let table: Vec<f64> = params[0]
            .data
            .iter()
            .enumerate()
            .map(|(i, _)| ((i * 7919) % 1000) as f64 * 1e-3 - 0.5)
            .collect();
        let x = [0.11f64, -0.23, 0.31, -0.4, 0.05, 0.2];
        let dim = enc.output_dim();
        let width = dim + 1;
        let weights: Vec<f64> = (0..2 * width)
            .map(|i| ((i % 5) as f64 - 2.0) * 0.3)
            .collect();
        let loss = |t: &[f64]| {
            let mut rows = vec![0.0; 2 * width];
            enc.forward_into_rows(t, &x, &mut rows, width, &mut PositionWorkspace::default());
            rows.iter()
                .zip(&weights)
                .enumerate()
                .filter(|(i, _)| i % width < dim)
                .map(|(_, (r, w))| r * w)
                .sum::<f64>()
        };
        let mut ws = PositionWorkspace::default();
        let mut rows = vec![0.0; 2 * width];
        enc.forward_into_rows(&table, &x, &mut rows, width, &mut ws);
        let mut grad = vec![0.0; table.len()];
        let mut refs = TensorRefs {
            data: &table,
            grad: &mut grad,
            touched: None,
        };
        enc.backward_from_rows(&mut refs, &x, &weights, width, &mut ws);
        let touched: Vec<usize> = (0..grad.len()).filter(|&i| grad[i] != 0.0).collect();
        assert!(touched.len() > 8, "the grid receives gradient");
        for &i in touched.iter().step_by(touched.len() / 6) {
            let h = 1e-4;
            let mut plus = table.clone();
            plus[i] += h;
            let mut minus = table.clone();
            minus[i] -= h;
            let numeric = (loss(&plus) - loss(&minus)) / (2.0 * h);
            assert!(
                (numeric - grad[i]).abs() < 1e-8 * (1.0 + grad[i].abs()),
                "table[{i}]: analytic {} numeric {numeric}",
                grad[i]
            );
        }
    }
}
