use lunette::correspond::*;
use lunette::evaluate::class_iou;
use lunette::mesh::*;
use lunette::segment::*;
use lunette::spectral::EigsOptions;
use nalgebra::DMatrix;

fn load(id: &str) -> (Segmenter, Vec<u32>) {
    let d = "../shared/data/psb-glasses";
    let bytes = std::fs::read(format!("{d}/off/{id}.off")).unwrap();
    let m = load_mesh(&format!("{id}.off"), &bytes, &NoFiles, ReadOptions::default()).unwrap();
    let s = Segmenter::new(m, &EigsOptions::default());
    let per_input: Vec<u32> = std::fs::read_to_string(format!("{d}/semantic3/{id}.lab")).unwrap().split_whitespace().map(|t| t.parse().unwrap()).collect();
    let truth = s.mesh.welded.input_face.iter().map(|&f| per_input[f as usize]).collect();
    (s, truth)
}

fn main() {
    let ids = ["41", "42", "43", "44", "45", "48", "49"];
    let models: Vec<_> = ids.iter().map(|i| load(i)).collect();
    let (mut raw_sum, mut fun_sum, mut n) = (0.0, 0.0, 0);
    for (i, (ss, st)) in models.iter().enumerate() {
        for (j, (ts, tt)) in models.iter().enumerate() {
            if i == j { continue; }
            let (bs, bt) = (ss.basis().unwrap(), ts.basis().unwrap());
            let rows: Vec<usize> = (0..bt.vectors.nrows()).collect();
            let maps = spectral_point_map(bs, bt, &rows, &PointMapOptions::default());
            let per_vertex = vertex_label_distribution(&ss.mesh.welded.mesh, st, 3);
            let mut p = DMatrix::zeros(ts.areas.len(), 3);
            let mut q = DMatrix::zeros(ts.areas.len(), 3);
            for (mapped, c) in &maps {
                p += face_label_distribution(&ts.mesh.welded.mesh, mapped, &per_vertex);
                let k = c.nrows();
                let coeffs = bs.project(&per_vertex, k); // k×3
                let g = bt.first(k) * (c * coeffs); // #Vt×3
                let ident: Vec<usize> = (0..g.nrows()).collect();
                q += face_label_distribution(&ts.mesh.welded.mesh, &ident, &g);
            }
            let a = argmax(&p); let b = argmax(&q);
            let r = class_iou(&a, tt, &ts.areas, 3)[2].unwrap_or(0.0);
            let f = class_iou(&b, tt, &ts.areas, 3)[2].unwrap_or(0.0);
            let acc_a = lunette::evaluate::area_accuracy(&a, tt, &ts.areas);
            let acc_b = lunette::evaluate::area_accuracy(&b, tt, &ts.areas);
            raw_sum += r; fun_sum += f; n += 1;
            println!("{}->{} point-map bridge {:.3} acc {:.4} | functional bridge {:.3} acc {:.4}", ids[i], ids[j], r, acc_a, f, acc_b);
        }
    }
    println!("mean point-map {:.3} functional {:.3}", raw_sum / n as f64, fun_sum / n as f64);
}
