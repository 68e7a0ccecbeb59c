//! Kalker 1990, Table E3, as typed in src/kalker.rs, against an independent
//! transcription: tests/data/kalker_table_e3.csv (c11, c22, c23 from
//! CONTACT's copy of Table E3, c33 for nu = 0 from the Handbook's Table 4.5
//! as OCR'd in seed 000; see the file's header for sources and gaps).
//!
//! Every non-empty entry of the file must equal the library's constant
//! exactly (the same decimal literal parses to the same f64). Empty
//! entries have no second source: c33 for nu = 1/4 and 1/2 (no public copy
//! found) and six c33 nu = 0 entries where the OCR is illegible. They are
//! counted, so that neither a source nor a gap can appear silently.

use railcontact::kalker::{TableRow, TABLE_A_OVER_B, TABLE_B_OVER_A};

const CSV: &str = include_str!("data/kalker_table_e3.csv");

/// One line of the file: block, row label g, coefficient, three columns
/// (None where the file has no independent value).
struct Entry {
    block: String,
    g: f64,
    coefficient: String,
    values: [Option<f64>; 3],
}

fn entries() -> Vec<Entry> {
    let mut lines = CSV
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    assert_eq!(
        lines.next(),
        Some("block,g,coefficient,nu0,nu025,nu05"),
        "header line"
    );
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 6, "six fields: {l}");
            let value = |s: &str| (!s.is_empty()).then(|| s.parse::<f64>().unwrap());
            Entry {
                block: f[0].to_string(),
                g: f[1].parse().unwrap(),
                coefficient: f[2].to_string(),
                values: [value(f[3]), value(f[4]), value(f[5])],
            }
        })
        .collect()
}

fn library_row(block: &str, g: f64) -> &'static TableRow {
    let table: &[TableRow] = match block {
        "a_over_b" => &TABLE_A_OVER_B,
        "b_over_a" => &TABLE_B_OVER_A,
        other => panic!("unknown block {other}"),
    };
    table
        .iter()
        .find(|r| r.g == g)
        .unwrap_or_else(|| panic!("no row {block} = {g} in src/kalker.rs"))
}

fn library_column(row: &TableRow, coefficient: &str) -> [f64; 3] {
    match coefficient {
        "c11" => row.c11,
        "c22" => row.c22,
        "c23" => row.c23,
        "c33" => row.c33,
        other => panic!("unknown coefficient {other}"),
    }
}

#[test]
fn every_transcribed_entry_equals_the_library_table_exactly() {
    let mut compared = 0;
    let mut mismatches = Vec::new();
    for e in entries() {
        let lib = library_column(library_row(&e.block, e.g), &e.coefficient);
        for (j, v) in e.values.iter().enumerate() {
            if let Some(v) = v {
                compared += 1;
                if *v != lib[j] {
                    mismatches.push(format!(
                        "{} {} {} nu#{j}: file {v}, src/kalker.rs {}",
                        e.block, e.g, e.coefficient, lib[j]
                    ));
                }
            }
        }
    }
    assert!(mismatches.is_empty(), "{mismatches:#?}");
    // 20 rows (the circle in both blocks) x 3 coefficients x 3 nu from
    // CONTACT, plus 14 legible c33 (nu = 0) entries of seed 000.
    assert_eq!(compared, 20 * 3 * 3 + 14);
}

#[test]
fn the_file_covers_every_row_and_coefficient_of_the_library_table() {
    let e = entries();
    assert_eq!(e.len(), 20 * 4);
    for (block, table) in [("a_over_b", &TABLE_A_OVER_B), ("b_over_a", &TABLE_B_OVER_A)] {
        for r in table.iter() {
            for c in ["c11", "c22", "c23", "c33"] {
                let n = e
                    .iter()
                    .filter(|x| x.block == block && x.g == r.g && x.coefficient == c)
                    .count();
                assert_eq!(n, 1, "{block} {} {c}", r.g);
            }
        }
    }
}

/// The honest gaps: c11, c22, c23 have a second source everywhere; c33
/// has none for nu = 1/4 and 1/2 (40 entries), and for nu = 0 only where
/// the OCR of seed 000 is legible (6 of 20 entries missing).
#[test]
fn unverified_entries_are_exactly_the_documented_gaps() {
    let mut missing = Vec::new();
    for e in entries() {
        for (j, v) in e.values.iter().enumerate() {
            if v.is_none() {
                assert_eq!(e.coefficient, "c33", "{} {} nu#{j}", e.block, e.g);
                missing.push((e.block.clone(), e.g, j));
            }
        }
    }
    let nu_quarter_half = missing.iter().filter(|m| m.2 > 0).count();
    assert_eq!(nu_quarter_half, 40, "c33 nu = 1/4, 1/2: no second source");
    let mut nu0: Vec<(String, f64)> = missing
        .iter()
        .filter(|m| m.2 == 0)
        .map(|m| (m.0.clone(), m.1))
        .collect();
    nu0.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let want: Vec<(String, f64)> = [
        ("a_over_b", 0.8),
        ("a_over_b", 0.9),
        ("a_over_b", 1.0),
        ("b_over_a", 0.6),
        ("b_over_a", 0.9),
        ("b_over_a", 1.0),
    ]
    .iter()
    .map(|(b, g)| (b.to_string(), *g))
    .collect();
    assert_eq!(nu0, want, "c33 nu = 0 entries illegible in seed 000");
}
