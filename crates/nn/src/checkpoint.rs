//! Save and load parameters and optimiser state as one safetensors file, so a run resumes exactly.
//!
//! Tensor names: `{parameter}.{view}` (e.g. `sdf.mlp.layers.0.weight_v`, `sdf.grid.table`), f32 with the view's
//! shape; `adam.exp_avg.{parameter}` and `adam.exp_avg_sq.{parameter}`, flat f32; `adam.row_step.{parameter}`,
//! u32 per row for sparse parameters. Metadata: `adam.step` (steps taken) and `format`. Save after a step, when
//! gradients are zero: gradients are not stored.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

use safetensors::tensor::{TensorInfo, TensorView as StView};
use safetensors::{Dtype, SafeTensors};
use serde::Serialize;

use crate::adam::Adam;
use crate::error::{NnError, Result};
use crate::param::Parameter;

/// Value of the `format` metadata entry.
const FORMAT: &str = "factored-neus-nn-1";

fn ck_err(path: &Path, message: impl Into<String>) -> NnError {
    NnError::Checkpoint {
        path: path.to_path_buf(),
        message: message.into(),
    }
}

/// Writes `params` and `adam` to `path` (through a temporary file renamed into place).
pub fn save(path: &Path, params: &[Parameter], adam: &Adam) -> Result<()> {
    let mut entries: Vec<(String, StView<'_>)> = Vec::new();
    let view = |dtype, shape: Vec<usize>, bytes| {
        StView::new(dtype, shape, bytes).map_err(|e| ck_err(path, e.to_string()))
    };
    for (p, state) in params.iter().zip(&adam.states) {
        for v in &p.views {
            let bytes = bytemuck::cast_slice(&p.data[v.offset..v.offset + v.len()]);
            entries.push((
                format!("{}.{}", p.name, v.name),
                view(Dtype::F32, v.shape.clone(), bytes)?,
            ));
        }
        let n = state.exp_avg.len();
        entries.push((
            format!("adam.exp_avg.{}", p.name),
            view(Dtype::F32, vec![n], bytemuck::cast_slice(&state.exp_avg))?,
        ));
        entries.push((
            format!("adam.exp_avg_sq.{}", p.name),
            view(Dtype::F32, vec![n], bytemuck::cast_slice(&state.exp_avg_sq))?,
        ));
        if let Some(steps) = &state.row_steps {
            entries.push((
                format!("adam.row_step.{}", p.name),
                view(Dtype::U32, vec![steps.len()], bytemuck::cast_slice(steps))?,
            ));
        }
    }
    let metadata = BTreeMap::from([
        ("adam.step", adam.step.to_string()),
        ("format", FORMAT.to_string()),
    ]);
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = std::path::PathBuf::from(tmp);
    write_safetensors(&tmp, entries, metadata)?;
    std::fs::rename(&tmp, path).map_err(|source| NnError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// A safetensors header: the metadata, then every tensor by name.
#[derive(Serialize)]
struct Header<'a> {
    #[serde(rename = "__metadata__")]
    metadata: BTreeMap<&'a str, String>,
    #[serde(flatten)]
    tensors: BTreeMap<&'a str, TensorInfo>,
}

/// Writes `entries` and `metadata` to `path` as a safetensors file whose bytes depend on nothing else.
///
/// `safetensors::serialize_to_file` takes the metadata as a `HashMap` and writes it in that map's iteration
/// order, which is drawn afresh for every map: two identical runs would write checkpoints that differ in their
/// header. Here every key is sorted. The data keep that crate's layout (by descending alignment, then by name),
/// so readers that map the file find every tensor aligned.
fn write_safetensors(
    path: &Path,
    mut entries: Vec<(String, StView<'_>)>,
    metadata: BTreeMap<&str, String>,
) -> Result<()> {
    entries.sort_by(|(a, x), (b, y)| y.dtype().cmp(&x.dtype()).then_with(|| a.cmp(b)));
    let mut offset = 0;
    let mut tensors = BTreeMap::new();
    for (name, view) in &entries {
        let end = offset + view.data().len();
        tensors.insert(
            name.as_str(),
            TensorInfo {
                dtype: view.dtype(),
                shape: view.shape().to_vec(),
                data_offsets: (offset, end),
            },
        );
        offset = end;
    }
    let mut header = serde_json::to_vec(&Header { metadata, tensors })
        .map_err(|e| ck_err(path, format!("cannot write the header: {e}")))?;
    // The data start 8-byte aligned; safetensors pads its header with spaces to get there.
    header.resize(header.len().next_multiple_of(8), b' ');
    let io = |source| NnError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut file = std::io::BufWriter::new(std::fs::File::create(path).map_err(io)?);
    file.write_all(&(header.len() as u64).to_le_bytes())
        .and_then(|()| file.write_all(&header))
        .map_err(io)?;
    for (_, view) in &entries {
        file.write_all(view.data()).map_err(io)?;
    }
    file.flush().map_err(io)
}

/// The names of the tensors a checkpoint holds (parameters as `name.view`, optimiser state as `adam.*`), so a
/// caller can tell which optional parts of a model were saved before building it.
pub fn tensor_names(path: &Path) -> Result<Vec<String>> {
    let bytes = read_bytes(path)?;
    let file = parse(path, &bytes)?;
    Ok(file.names().into_iter().map(str::to_string).collect())
}

/// The whole file, or an error naming it.
fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|source| NnError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// The safetensors view of `bytes`, or an error naming `path`.
fn parse<'a>(path: &Path, bytes: &'a [u8]) -> Result<SafeTensors<'a>> {
    SafeTensors::deserialize(bytes)
        .map_err(|e| ck_err(path, format!("not a safetensors file: {e}")))
}

/// Reads a checkpoint written by [`save`] into `params` and `adam`, which must have the same names and shapes.
pub fn load(path: &Path, params: &mut [Parameter], adam: &mut Adam) -> Result<()> {
    let bytes = read_bytes(path)?;
    let file = parse(path, &bytes)?;
    let (_, meta) = SafeTensors::read_metadata(&bytes).map_err(|e| ck_err(path, e.to_string()))?;
    let step = meta
        .metadata()
        .as_ref()
        .and_then(|m| m.get("adam.step"))
        .ok_or_else(|| ck_err(path, "metadata has no adam.step"))?;
    let step: u64 = step
        .parse()
        .map_err(|_| ck_err(path, format!("adam.step {step:?} is not an integer")))?;
    if adam.states.len() != params.len() {
        return Err(ck_err(
            path,
            "optimiser and parameter list differ in length",
        ));
    }
    let read_into = |name: &str, dtype: Dtype, shape: &[usize], out: &mut [u8]| -> Result<()> {
        let t = file
            .tensor(name)
            .map_err(|_| ck_err(path, format!("tensor {name} is missing")))?;
        if t.dtype() != dtype || t.shape() != shape {
            return Err(ck_err(
                path,
                format!(
                    "tensor {name} is {:?} {:?}, the model expects {dtype:?} {shape:?}",
                    t.dtype(),
                    t.shape()
                ),
            ));
        }
        out.copy_from_slice(t.data());
        Ok(())
    };
    for (p, state) in params.iter_mut().zip(&mut adam.states) {
        for v in &p.views {
            let out = bytemuck::cast_slice_mut(&mut p.data[v.offset..v.offset + v.len()]);
            read_into(&format!("{}.{}", p.name, v.name), Dtype::F32, &v.shape, out)?;
        }
        let n = [state.exp_avg.len()];
        read_into(
            &format!("adam.exp_avg.{}", p.name),
            Dtype::F32,
            &n,
            bytemuck::cast_slice_mut(&mut state.exp_avg),
        )?;
        read_into(
            &format!("adam.exp_avg_sq.{}", p.name),
            Dtype::F32,
            &n,
            bytemuck::cast_slice_mut(&mut state.exp_avg_sq),
        )?;
        if let Some(steps) = &mut state.row_steps {
            let n = [steps.len()];
            read_into(
                &format!("adam.row_step.{}", p.name),
                Dtype::U32,
                &n,
                bytemuck::cast_slice_mut(steps),
            )?;
        }
        p.zero_grad();
    }
    adam.step = step;
    Ok(())
}
