//! Trainable parameters: flat f32 buffers with named sub-tensors, their gradients, and the rows a sparse
//! backward touched.

/// A named sub-tensor of a [`Parameter`]'s flat buffer (what a checkpoint stores under `"{parameter}.{name}"`).
#[derive(Clone, Debug, PartialEq)]
pub struct TensorView {
    /// Name within the parameter, e.g. `layers.0.weight`.
    pub name: String,
    /// Shape, row-major.
    pub shape: Vec<usize>,
    /// Offset of the first element in the flat buffer.
    pub offset: usize,
}

impl TensorView {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }

    /// True when the tensor has no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Rows of a table (of `row_width` values each) that received a gradient since the last optimiser step.
#[derive(Clone, Debug, PartialEq)]
pub struct TouchedRows {
    /// Values per row.
    pub row_width: usize,
    /// One flag per row (a byte rather than a bit, so parallel writers of disjoint rows never share a word).
    pub flags: Vec<u8>,
}

/// One trainable module's values (one optimiser group, with its own learning rate).
#[derive(Clone, Debug)]
pub struct Parameter {
    /// Unique name (checkpoint prefix), e.g. `sdf.grid`.
    pub name: String,
    /// The values, laid out as `views` describe.
    pub data: Vec<f32>,
    /// Gradient accumulated by backward calls since the last step; the optimiser step clears it.
    pub grad: Vec<f32>,
    /// Named sub-tensors covering `data` exactly once.
    pub views: Vec<TensorView>,
    /// Base learning rate of this group (multiplied by the schedule's factor).
    pub lr: f32,
    /// Present for tables updated sparsely: only touched rows are stepped.
    pub touched: Option<TouchedRows>,
}

/// The three borrows a backward pass needs at once.
pub struct ParamSplit<'a> {
    /// Values (read).
    pub data: &'a [f32],
    /// Gradient (accumulated into).
    pub grad: &'a mut [f32],
    /// Touched-row flags, for sparse parameters.
    pub touched: Option<&'a mut [u8]>,
}

impl Parameter {
    /// A dense parameter holding `data`, with zero gradient.
    pub fn dense(name: impl Into<String>, data: Vec<f32>, views: Vec<TensorView>, lr: f32) -> Self {
        let grad = vec![0.0; data.len()];
        Parameter {
            name: name.into(),
            data,
            grad,
            views,
            lr,
            touched: None,
        }
    }

    /// A table of rows of `row_width` values, stepped sparsely (only rows a backward touched).
    pub fn sparse_rows(
        name: impl Into<String>,
        data: Vec<f32>,
        views: Vec<TensorView>,
        lr: f32,
        row_width: usize,
    ) -> Self {
        let rows = data.len() / row_width.max(1);
        let mut p = Parameter::dense(name, data, views, lr);
        p.touched = Some(TouchedRows {
            row_width,
            flags: vec![0; rows],
        });
        p
    }

    /// Borrows values, gradient and touched flags together.
    pub fn split(&mut self) -> ParamSplit<'_> {
        ParamSplit {
            data: &self.data,
            grad: &mut self.grad,
            touched: self.touched.as_mut().map(|t| t.flags.as_mut_slice()),
        }
    }

    /// Sets the gradient (and touched flags) to zero.
    pub fn zero_grad(&mut self) {
        self.grad.iter_mut().for_each(|g| *g = 0.0);
        if let Some(t) = &mut self.touched {
            t.flags.iter_mut().for_each(|f| *f = 0);
        }
    }
}
