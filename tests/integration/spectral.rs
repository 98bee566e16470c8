//! The Lanczos solver against dense solves, the sphere's known spectrum, disconnected pieces.

use lunette::generate::{generate_frame, icosphere, FrameParams};
use lunette::mesh::{topology, TriMesh};
use lunette::spectral::{cotmatrix, eigs, eigs_dense, fiedler, massmatrix, Eigen, EigsOptions};
use nalgebra::DVector;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn solve(mesh: &TriMesh, options: EigsOptions) -> Eigen {
    let t = topology(mesh);
    let (l, m) = (cotmatrix(mesh), massmatrix(mesh));
    eigs(&l, &m, &t.vertex_component, t.components, &options, &mut |_| true).unwrap().0
}

fn lanczos_only(k: usize) -> EigsOptions {
    EigsOptions { k, dense_below: 0, ..Default::default() }
}

/// Relative residual ‖Lx − λMx‖ / (|λ|‖Mx‖ + ‖Lx‖) of every pair, and ‖XᵀMX − I‖∞.
fn check_pairs(mesh: &TriMesh, e: &Eigen) {
    let (l, m) = (cotmatrix(mesh), massmatrix(mesh));
    let mass = DVector::from_vec(m);
    let l_norm = l.triplet_iter().map(|(_, _, v)| v.abs()).fold(0.0, f64::max);
    for (c, &lambda) in e.values.iter().enumerate() {
        let x = e.vectors.column(c).into_owned();
        let lx = &l * &x;
        let mx = x.component_mul(&mass);
        let numerator = (&lx - &mx * lambda).norm();
        // For λ = 0 the relative measure is 0/0: there Lx itself must vanish against ‖L‖‖x‖.
        let r = numerator / (lambda.abs() * mx.norm() + lx.norm()).max(1e-6 * l_norm * x.norm());
        assert!(r < 1e-8, "pair {c} (λ = {lambda:e}): residual {r:e}");
    }
    let mut mv = e.vectors.clone();
    for (r, mut row) in mv.row_iter_mut().enumerate() {
        row *= mass[r];
    }
    let gram = e.vectors.transpose() * mv;
    let off = (gram - nalgebra::DMatrix::identity(e.values.len(), e.values.len())).abs().max();
    assert!(off < 1e-10, "M-orthonormality off by {off:e}");
}

fn jittered(mut mesh: TriMesh, amount: f64) -> TriMesh {
    let mut state = 12345u64;
    for p in &mut mesh.positions {
        for c in p.iter_mut() {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            *c += amount * (((state >> 33) as f64 / (1u64 << 31) as f64) - 0.5);
        }
    }
    mesh
}

#[test]
fn lanczos_matches_a_dense_solve() {
    let meshes = [
        jittered(icosphere(3), 0.01),
        generate_frame(&FrameParams { resolution: 36, ..Default::default() }).mesh,
    ];
    for mesh in &meshes {
        let k = 30;
        let e = solve(mesh, lanczos_only(k));
        let (dense, dense_vectors) = eigs_dense(&cotmatrix(mesh), &massmatrix(mesh));
        let scale = dense[k - 1];
        for i in 0..k {
            let err = (e.values[i] - dense[i]).abs() / dense[i].abs().max(1e-3 * scale);
            assert!(err < 1e-8, "λ{i}: {} vs dense {} ({err:e})", e.values[i], dense[i]);
        }
        check_pairs(mesh, &e);
        check_spans(mesh, &e, &dense, &dense_vectors);
    }
}

/// Every cluster of equal eigenvalues (within 1e-6) that lies wholly among the first k: the
/// Lanczos vectors span the dense solve's eigenspace (each keeps its M-norm, 1, on projection).
fn check_spans(mesh: &TriMesh, e: &Eigen, dense: &[f64], vectors: &nalgebra::DMatrix<f64>) {
    let mass = massmatrix(mesh);
    let k = e.values.len();
    let floor = 1e-3 * dense[k - 1];
    let mut start = 0;
    while start < k {
        let mut end = start + 1;
        while end < dense.len() && (dense[end] - dense[start]).abs() <= 1e-6 * dense[end].abs().max(floor) {
            end += 1;
        }
        if end > k {
            break;
        }
        for c in start..end {
            let projected: f64 = (start..end)
                .map(|d| (0..mass.len()).map(|v| e.vectors[(v, c)] * vectors[(v, d)] * mass[v]).sum::<f64>().powi(2))
                .sum();
            assert!((1.0 - projected).abs() < 1e-9, "vector {c} outside λ{start}..λ{end}'s eigenspace: {projected}");
        }
        start = end;
    }
}

#[test]
fn pieces_of_three_sizes_match_their_dense_spectra() {
    // Each 642-vertex piece is small beside k = 50 (basis 154): its iteration restarts, where
    // the null pair's θ, thousands of times the others', once stalled the residuals.
    let unit = jittered(icosphere(3), 0.01);
    let (dense, _) = eigs_dense(&cotmatrix(&unit), &massmatrix(&unit));
    let radii = [1.0, 1.3, 1.7];
    let mut mesh = TriMesh { positions: Vec::new(), faces: Vec::new() };
    for (p, r) in radii.iter().enumerate() {
        let mut piece = unit.clone();
        for x in &mut piece.positions {
            *x = [x[0] * r + 4.0 * p as f64, x[1] * r, x[2] * r];
        }
        mesh.append(&piece);
    }
    let e = solve(&mesh, lanczos_only(50));
    // The cotangent Laplacian is scale-free and the mass grows as r²: each piece's λ/r².
    let mut expected: Vec<f64> = radii.iter().flat_map(|r| dense.iter().map(move |l| l / (r * r))).collect();
    expected.sort_by(f64::total_cmp);
    let scale = expected[49];
    for (i, (got, want)) in e.values.iter().zip(&expected).enumerate() {
        let err = (got - want).abs() / want.abs().max(1e-3 * scale);
        assert!(err < 1e-8, "λ{i}: {got} vs {want} ({err:e})");
    }
    check_pairs(&mesh, &e);
}

#[test]
fn the_fiedler_vector_is_the_dense_solves_second() {
    let mesh = generate_frame(&FrameParams { resolution: 36, ..Default::default() }).mesh;
    let phi = fiedler(&mesh).unwrap();
    let (values, vectors) = eigs_dense(&cotmatrix(&mesh), &massmatrix(&mesh));
    assert!(values[2] - values[1] > 1e-3 * values[2], "λ1 is simple: {values:?}");
    let mass = massmatrix(&mesh);
    // M-normalised, so ±1 against the dense vector (sign is free).
    let overlap: f64 = (0..mass.len()).map(|v| phi[v] * vectors[(v, 1)] * mass[v]).sum();
    assert!((overlap.abs() - 1.0).abs() < 1e-6, "⟨φ, dense φ1⟩_M = {overlap}");
}

#[test]
fn unit_sphere_spectrum_clusters_as_l_l_plus_1() {
    let sphere = icosphere(4); // exact icosahedral symmetry: degenerate eigenvalues
    let e = solve(&sphere, lanczos_only(16));
    let mut at = 0;
    for l in 0..4 {
        let exact = (l * (l + 1)) as f64;
        for _ in 0..2 * l + 1 {
            let got = e.values[at];
            assert!((got - exact).abs() <= 0.02 * exact + 1e-9, "λ{at} = {got}, expected ≈ {exact}");
            at += 1;
        }
    }
    check_pairs(&sphere, &e);
}

#[test]
fn two_pieces_give_two_zero_eigenvalues() {
    let mut two = icosphere(3);
    let mut other = icosphere(3);
    for p in &mut other.positions {
        p[0] += 3.0;
    }
    two.append(&other);
    let e = solve(&two, lanczos_only(10));
    assert!(e.values[0].abs() < 1e-9 && e.values[1].abs() < 1e-9, "{:?}", &e.values[..3]);
    assert!(e.values[2] > 1.0);
    // Identical pieces: every eigenvalue twice.
    assert!((e.values[2] - e.values[3]).abs() < 1e-9 * e.values[2]);
    check_pairs(&two, &e);
}

#[test]
fn same_mesh_same_eigenpairs() {
    let mesh = generate_frame(&FrameParams { resolution: 50, ..Default::default() }).mesh;
    let (a, b) = (solve(&mesh, lanczos_only(20)), solve(&mesh, lanczos_only(20)));
    assert_eq!(a.values, b.values);
    assert_eq!(a.vectors, b.vectors);
}

#[test]
fn psb_glasses_spectrum_is_sound() {
    let mesh = crate::common::load("45.off", crate::common::psb_off(45));
    let e = lunette::spectral::spectrum(&mesh, &EigsOptions::default(), &mut |_| true).unwrap().0;
    assert_eq!(e.values.len(), 50);
    assert!(e.values[0].abs() < 1e-8 && e.values[1] > 0.0);
    assert!(e.values.windows(2).all(|w| w[0] <= w[1]));
    check_pairs(&mesh.welded.mesh, &e);
}
