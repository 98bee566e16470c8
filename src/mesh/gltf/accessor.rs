//! Bounds-checked accessor reads: strides, every component type, normalisation, sparse.

use super::buffers::view_bytes;
use crate::mesh::MeshError;
use gltf::accessor::{DataType, Dimensions};

/// Reads a VEC3 accessor into #N×3 positions.
pub fn read_positions(accessor: &gltf::Accessor, buffers: &[Vec<u8>]) -> Result<Vec<[f64; 3]>, MeshError> {
    if accessor.dimensions() != Dimensions::Vec3 {
        return Err(MeshError::Gltf(format!("POSITION accessor {} is not VEC3", accessor.index())));
    }
    let flat = read_components(accessor, buffers)?;
    Ok(flat.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect())
}

/// Reads a SCALAR index accessor (u8, u16 or u32).
pub fn read_indices(accessor: &gltf::Accessor, buffers: &[Vec<u8>]) -> Result<Vec<u32>, MeshError> {
    let integer = matches!(accessor.data_type(), DataType::U8 | DataType::U16 | DataType::U32);
    if accessor.dimensions() != Dimensions::Scalar || !integer {
        return Err(MeshError::Gltf(format!("index accessor {} is not unsigned integer SCALAR", accessor.index())));
    }
    Ok(read_components(accessor, buffers)?.into_iter().map(|v| v as u32).collect())
}

/// All components of an accessor as f64, count × dimension values, sparse substitution applied.
fn read_components(accessor: &gltf::Accessor, buffers: &[Vec<u8>]) -> Result<Vec<f64>, MeshError> {
    let dims = accessor.dimensions().multiplicity();
    let ty = accessor.data_type();
    let count = accessor.count();
    let mut values = match accessor.view() {
        Some(view) => read_strided(buffers, &view, accessor.offset(), count, ty, dims, accessor.index())?,
        None => {
            check_allocation(count * dims, buffers)?;
            vec![0.0; count * dims]
        }
    };
    if let Some(sparse) = accessor.sparse() {
        let n = sparse.count();
        let idx_view = sparse.indices().view();
        let idx_ty = match sparse.indices().index_type() {
            gltf::accessor::sparse::IndexType::U8 => DataType::U8,
            gltf::accessor::sparse::IndexType::U16 => DataType::U16,
            gltf::accessor::sparse::IndexType::U32 => DataType::U32,
        };
        let idx = read_strided(buffers, &idx_view, sparse.indices().offset(), n, idx_ty, 1, accessor.index())?;
        let val = read_strided(buffers, &sparse.values().view(), sparse.values().offset(), n, ty, dims, accessor.index())?;
        for (k, &i) in idx.iter().enumerate() {
            let i = i as usize;
            if i >= count {
                return Err(MeshError::Gltf(format!("sparse index {i} beyond accessor {} count {count}", accessor.index())));
            }
            values[i * dims..(i + 1) * dims].copy_from_slice(&val[k * dims..(k + 1) * dims]);
        }
    }
    if accessor.normalized() {
        for v in &mut values {
            *v = normalise(*v, ty);
        }
    }
    Ok(values)
}

fn read_strided(
    buffers: &[Vec<u8>],
    view: &gltf::buffer::View,
    offset: usize,
    count: usize,
    ty: DataType,
    dims: usize,
    accessor: usize,
) -> Result<Vec<f64>, MeshError> {
    let size = ty.size();
    let elem = size * dims;
    let stride = view.stride().unwrap_or(elem).max(elem);
    let view_bytes = view_bytes(buffers, view)?;
    let needed = match count {
        0 => Some(offset),
        _ => (count - 1).checked_mul(stride).and_then(|s| s.checked_add(offset)).and_then(|s| s.checked_add(elem)),
    };
    let data = needed
        .and_then(|end| view_bytes.get(offset..end))
        .ok_or_else(|| MeshError::truncated("glTF", format!("accessor {accessor} runs past its buffer view")))?;
    let mut out = Vec::with_capacity(count * dims);
    for i in 0..count {
        let at = i * stride;
        for c in 0..dims {
            out.push(decode(&data[at + c * size..at + (c + 1) * size], ty));
        }
    }
    Ok(out)
}

fn check_allocation(n: usize, buffers: &[Vec<u8>]) -> Result<(), MeshError> {
    // An accessor without a view is all zeros; its count must still be plausible for the file.
    let available: usize = buffers.iter().map(Vec::len).sum::<usize>() + (1 << 20);
    if n > available * 8 {
        return Err(MeshError::Gltf(format!("an accessor declares {n} values without data")));
    }
    Ok(())
}

fn decode(b: &[u8], ty: DataType) -> f64 {
    match ty {
        DataType::I8 => b[0] as i8 as f64,
        DataType::U8 => b[0] as f64,
        DataType::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
        DataType::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
        DataType::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        DataType::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
    }
}

/// A normalised integer component `v` of type `ty` as the fraction it stands for.
pub fn normalise(v: f64, ty: DataType) -> f64 {
    match ty {
        DataType::I8 => (v / 127.0).max(-1.0),
        DataType::U8 => v / 255.0,
        DataType::I16 => (v / 32767.0).max(-1.0),
        DataType::U16 => v / 65535.0,
        _ => v,
    }
}
