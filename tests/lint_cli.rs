//! `celkit lint` driven as a user would: generated assets with one mistake
//! each, the formats, the filters, exit codes, batches and determinism.

use crate::support::lint::{
    celkit, codes, colors_mut, grid, lint_json, problems, seam_copies, write,
};
use crate::support::report::{json_reports, only_report_in, uris};

const COLOR: &str = "/meshes/0/primitives/0/attributes/COLOR_0";

#[test]
fn a_clean_asset_exits_0_with_a_validator_shaped_report_and_statistics() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "clean.gltf", vec![grid(8)]);
    let (code, report) = lint_json(&path, &[]);
    assert_eq!(code, Some(0), "{report:#}");
    // An info: the rim without a line.
    assert_eq!(codes(&report), ["NO_OUTLINE"]);
    assert_eq!(report["issues"]["numErrors"], 0);
    assert_eq!(report["issues"]["truncated"], false);
    assert!(report["uri"].as_str().unwrap().ends_with("clean.gltf"));
    let stats = &report["info"]["primitives"][0];
    assert_eq!(stats["vertices"], 81 + 9);
    assert_eq!(stats["coincidentCorners"]["groups"], 9);
    let a = &stats["color"]["channels"]["A"];
    assert_eq!(a["min"].as_f64().unwrap(), 0.0);
    assert!((a["max"].as_f64().unwrap() - 0.575).abs() < 1e-6);
    assert_eq!(stats["color"]["channels"]["R"]["atStandard"], 1.0);
    let histogram: u64 = a["histogram"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert_eq!(histogram, 90);
}

#[test]
fn a_torn_seam_exits_1_with_one_finding_for_the_accessor() {
    let dir = tempfile::tempdir().unwrap();
    let mut mesh = grid(8);
    // Inside the rim only, so the border keeps A = 0.
    for i in seam_copies(&mesh, 8).skip(1).take(7) {
        colors_mut(&mut mesh)[i][3] = 0.9;
    }
    let path = write(dir.path(), "seam.gltf", vec![mesh]);
    let (code, report) = lint_json(&path, &[]);
    assert_eq!(code, Some(1));
    // Over edges an eighth of the grid long, the change to 0.9 is a gentle
    // gradient at the target view, not a jump.
    assert_eq!(
        problems(&report),
        vec![("CONTROL_SEAM".to_string(), COLOR.to_string())]
    );
    let seam = &report["issues"]["messages"][0];
    assert_eq!(seam["severity"], 0);
    assert_eq!(seam["location"]["count"], 14);
    assert!(seam["hint"].as_str().unwrap().contains("weld"));
}

#[test]
fn ignore_only_severity_and_deny_warnings_change_findings_and_exit_code() {
    let dir = tempfile::tempdir().unwrap();
    let mut mesh = grid(4);
    for c in colors_mut(&mut mesh) {
        *c = [1.0; 4];
    }
    let path = write(dir.path(), "white.gltf", vec![mesh]);
    // White everywhere: unpainted (warning), A = 1 on the open rim
    // (warning). B = 1 buries nothing: a flat card hides no overlap.
    let (code, report) = lint_json(&path, &[]);
    assert_eq!(code, Some(0), "{report:#}");
    assert_eq!(
        codes(&report),
        vec!["COLOR_UNPAINTED", "OUTLINE_OPEN_BORDER"]
    );
    let (code, _) = lint_json(&path, &["--deny", "warnings"]);
    assert_eq!(code, Some(1));
    let (code, report) = lint_json(
        &path,
        &[
            "--ignore",
            "color_unpainted,OUTLINE_OPEN_BORDER",
            "--deny",
            "warnings",
        ],
    );
    assert_eq!(code, Some(0));
    assert_eq!(codes(&report), Vec::<String>::new());
    let (code, report) = lint_json(
        &path,
        &[
            "--only",
            "COLOR_UNPAINTED",
            "--severity",
            "COLOR_UNPAINTED=error",
        ],
    );
    assert_eq!(code, Some(1));
    assert_eq!(codes(&report), vec!["COLOR_UNPAINTED"]);
    assert_eq!(report["issues"]["numErrors"], 1);
    let out = celkit(&["lint", path.to_str().unwrap(), "--ignore", "NOT_A_RULE"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("NOT_A_RULE"));
}

#[test]
fn profiles_by_name_and_file_and_bad_profiles_exit_2_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "clean.glb", vec![grid(4)]);
    let (code, _) = lint_json(&path, &["--profile", "ggxrd-multiplicative"]);
    assert_eq!(code, Some(0));
    // A studio profile whose outline is so thin that the standard line flickers.
    let mut profile: serde_json::Value =
        serde_json::to_value(cel_profile::Profile::ggxrd()).unwrap();
    profile["outline"]["width"] = 0.0005.into();
    let file = dir.path().join("thin.json");
    std::fs::write(&file, profile.to_string()).unwrap();
    let (code, report) = lint_json(&path, &["--profile", file.to_str().unwrap()]);
    assert_eq!(code, Some(0));
    assert_eq!(codes(&report), vec!["NO_OUTLINE", "OUTLINE_SUBPIXEL"]);
    profile["outline"]["widht"] = 1.0.into();
    std::fs::write(&file, profile.to_string()).unwrap();
    let out = celkit(&[
        "lint",
        path.to_str().unwrap(),
        "--profile",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("widht"));
    let out = celkit(&[
        "lint",
        path.to_str().unwrap(),
        "--profile",
        "no-such-profile",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_folder_lints_every_asset_reports_in_order_and_an_unreadable_file_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "b_clean.gltf", vec![grid(4)]);
    let mut broken = grid(4);
    broken.color = None;
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    write(&dir.path().join("sub"), "a_nocolor.glb", vec![broken]);
    let out = celkit(&[
        "lint",
        dir.path().to_str().unwrap(),
        "--format",
        "json",
        "--jobs",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let uris = uris(&json_reports(&out));
    assert!(
        uris[0].ends_with("b_clean.gltf") && uris[1].ends_with("a_nocolor.glb"),
        "{uris:?}"
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("2 file(s): 1 clean, 1 failed"), "{stderr}");
    assert!(
        stderr.contains("failed: ") && stderr.contains("a_nocolor.glb"),
        "{stderr}"
    );

    std::fs::write(dir.path().join("c_broken.gltf"), "{ not json").unwrap();
    let out = celkit(&["lint", dir.path().to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("c_broken.gltf: JSON line 1"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn output_is_the_same_bytes_for_any_job_count_and_sarif_names_the_rules() {
    let dir = tempfile::tempdir().unwrap();
    for i in 0..4 {
        let mut mesh = grid(6);
        // A hairline dip two vertices inside the rim, off the seam column 3.
        let dip = &mut colors_mut(&mut mesh)[[16, 18, 30, 32][i]];
        dip[1] = 0.0;
        dip[3] = 0.1;
        write(dir.path(), &format!("m{i}.gltf"), vec![mesh]);
    }
    let run = |jobs: &str, format: &str| {
        celkit(&[
            "lint",
            dir.path().to_str().unwrap(),
            "--format",
            format,
            "--jobs",
            jobs,
        ])
        .stdout
    };
    assert_eq!(run("1", "json"), run("2", "json"));
    assert_eq!(run("1", "sarif"), run("3", "sarif"));
    let sarif: serde_json::Value = serde_json::from_slice(&run("2", "sarif")).unwrap();
    assert_eq!(sarif["version"], "2.1.0");
    let results = sarif["runs"][0]["results"].as_array().unwrap();
    let rule = |r: &&serde_json::Value| r["ruleId"] == "OUTLINE_SUBPIXEL";
    assert_eq!(results.iter().filter(rule).count(), 4);
    assert!(results
        .iter()
        .all(|r| rule(&r) || r["ruleId"] == "NO_OUTLINE"));
    let human = String::from_utf8(run("1", "human")).unwrap();
    assert!(human.contains("warning[OUTLINE_SUBPIXEL]"), "{human}");
    assert!(human.contains(&format!("--> {COLOR}")), "{human}");
    assert!(!human.contains('\x1b'), "no colour when piped");
}

#[test]
fn report_goes_to_the_output_file_and_never_over_an_input() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "clean.gltf", vec![grid(4)]);
    let out_file = dir.path().join("report.json");
    let out = celkit(&[
        "lint",
        path.to_str().unwrap(),
        "--format",
        "json",
        "-o",
        out_file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(out.stdout.is_empty());
    let report = only_report_in(&out_file);
    assert_eq!(report["issues"]["numErrors"], 0);
    let before = std::fs::read(&path).unwrap();
    let out = celkit(&["lint", path.to_str().unwrap(), "-o", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read(&path).unwrap(), before);
}
