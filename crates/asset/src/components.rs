//! Connected components of a triangle mesh, and removing triangles or vertices while keeping indices valid.
//!
//! Two triangles are connected when they share a vertex index (marching-cubes output is welded, so this is
//! also geometric contact). The largest component is the one with the most surface **area**, so a big surface
//! made of few large triangles is not beaten by a noisy cluster of many small ones.

use scene::mesh::TriMesh;

use crate::measure::triangle_area;

/// Per-triangle component labels, numbered 0.. in order of each component's first triangle.
#[derive(Clone, Debug, PartialEq)]
pub struct Components {
    /// The component of each triangle.
    pub labels: Vec<u32>,
    /// Number of components.
    pub count: usize,
}

/// Labels the connected components of `mesh`.
pub fn triangle_components(mesh: &TriMesh) -> Components {
    let mut parent: Vec<u32> = (0..mesh.positions.len() as u32).collect();
    for t in &mesh.triangles {
        union(&mut parent, t[0], t[1]);
        union(&mut parent, t[0], t[2]);
    }
    let mut label_of_root = vec![u32::MAX; mesh.positions.len()];
    let mut count = 0u32;
    let labels = mesh
        .triangles
        .iter()
        .map(|t| {
            let root = find(&mut parent, t[0]) as usize;
            if label_of_root[root] == u32::MAX {
                label_of_root[root] = count;
                count += 1;
            }
            label_of_root[root]
        })
        .collect();
    Components {
        labels,
        count: count as usize,
    }
}

/// The component with the largest surface area (ties go to the earliest component), unreferenced vertices dropped.
pub fn keep_largest_component(mesh: &TriMesh) -> TriMesh {
    let components = triangle_components(mesh);
    let mut areas = vec![0.0f64; components.count];
    for (t, &label) in components.labels.iter().enumerate() {
        areas[label as usize] += triangle_area(mesh, t);
    }
    let mut largest = 0u32;
    for (label, &area) in areas.iter().enumerate() {
        if area > areas[largest as usize] {
            largest = label as u32;
        }
    }
    let keep: Vec<bool> = components.labels.iter().map(|&l| l == largest).collect();
    retain_triangles(mesh, &keep)
}

/// Keeps the triangles whose `keep` flag is set (one flag per triangle) and drops vertices no longer referenced,
/// preserving the order of what remains.
///
/// # Panics
/// When `keep` does not have one flag per triangle (a caller bug, not bad input).
pub fn retain_triangles(mesh: &TriMesh, keep: &[bool]) -> TriMesh {
    assert_eq!(
        keep.len(),
        mesh.triangles.len(),
        "one keep flag per triangle"
    );
    let triangles: Vec<[u32; 3]> = mesh
        .triangles
        .iter()
        .zip(keep)
        .filter(|&(_, &k)| k)
        .map(|(t, _)| *t)
        .collect();
    compact(&mesh.positions, triangles)
}

/// Drops vertices that no triangle references, preserving the order of the rest.
pub fn remove_unreferenced_vertices(mesh: &TriMesh) -> TriMesh {
    compact(&mesh.positions, mesh.triangles.clone())
}

fn compact(positions: &[glam::DVec3], mut triangles: Vec<[u32; 3]>) -> TriMesh {
    let mut new_index = vec![u32::MAX; positions.len()];
    for t in &triangles {
        for &v in t {
            new_index[v as usize] = 0;
        }
    }
    let mut kept = Vec::new();
    for (old, slot) in new_index.iter_mut().enumerate() {
        if *slot == 0 {
            *slot = kept.len() as u32;
            kept.push(positions[old]);
        }
    }
    for t in &mut triangles {
        *t = t.map(|v| new_index[v as usize]);
    }
    TriMesh {
        positions: kept,
        triangles,
    }
}

fn find(parent: &mut [u32], mut v: u32) -> u32 {
    while parent[v as usize] != v {
        // Path halving keeps the trees shallow without recursion.
        let grandparent = parent[parent[v as usize] as usize];
        parent[v as usize] = grandparent;
        v = grandparent;
    }
    v
}

fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    // Always linking under the smaller index makes the forest depend only on the triangle list, not on luck.
    if ra < rb {
        parent[rb as usize] = ra;
    } else if rb < ra {
        parent[ra as usize] = rb;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    /// A tetrahedron of edge scale `size` at `offset`, outward wound.
    pub(crate) fn tetrahedron(size: f64, offset: DVec3) -> TriMesh {
        let positions = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z]
            .map(|p| p * size + offset)
            .to_vec();
        TriMesh {
            positions,
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        }
    }

    fn merged(parts: &[TriMesh]) -> TriMesh {
        let mut mesh = TriMesh::default();
        for part in parts {
            let base = mesh.positions.len() as u32;
            mesh.positions.extend(&part.positions);
            mesh.triangles
                .extend(part.triangles.iter().map(|t| t.map(|v| v + base)));
        }
        mesh
    }

    #[test]
    fn components_are_labelled_in_order() {
        let mesh = merged(&[
            tetrahedron(1.0, DVec3::ZERO),
            tetrahedron(1.0, DVec3::splat(5.0)),
        ]);
        let components = triangle_components(&mesh);
        assert_eq!(components.count, 2);
        assert_eq!(components.labels, vec![0, 0, 0, 0, 1, 1, 1, 1]);
    }

    #[test]
    fn largest_component_is_chosen_by_area() {
        let small = tetrahedron(0.5, DVec3::ZERO);
        let large = tetrahedron(2.0, DVec3::splat(5.0));
        let mut stray = TriMesh::default();
        stray.positions.push(DVec3::splat(-9.0));
        let mut parts = vec![small, large.clone()];
        parts.push(stray);
        let kept = keep_largest_component(&merged(&parts));
        assert_eq!(kept, large);
    }

    #[test]
    fn retaining_triangles_compacts_vertices() {
        let mesh = tetrahedron(1.0, DVec3::ZERO);
        let kept = retain_triangles(&mesh, &[false, false, false, true]);
        assert_eq!(kept.positions, vec![DVec3::X, DVec3::Y, DVec3::Z]);
        assert_eq!(kept.triangles, vec![[0, 1, 2]]);
        let mut padded = mesh.clone();
        padded.positions.insert(0, DVec3::splat(3.0));
        padded
            .triangles
            .iter_mut()
            .for_each(|t| *t = t.map(|v| v + 1));
        assert_eq!(remove_unreferenced_vertices(&padded), mesh);
    }
}
