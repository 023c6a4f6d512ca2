//! The .fmu archive: the layout of spec 2.3, and the same bytes for the same inputs.

mod common;

use std::io::Read;

use fmu_exporter::package::{entries, zip_bytes};

const LIBRARY: &[u8] = b"\x7fELF stand-in for the shared library";

fn unzip(bytes: &[u8]) -> Vec<(String, Vec<u8>)> {
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("a zip file");
    (0..archive.len())
        .map(|i| {
            let mut file = archive.by_index(i).unwrap();
            let mut contents = Vec::new();
            file.read_to_end(&mut contents).unwrap();
            (file.name().expect("UTF-8 name").to_string(), contents)
        })
        .collect()
}

#[test]
fn layout_of_spec_2_3() {
    let bytes =
        zip_bytes(&entries(&common::info(), &common::variables(), LIBRARY).unwrap()).unwrap();
    let files = unzip(&bytes);
    let names: Vec<_> = files.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "binaries/linux64/Tank.so",
            "documentation/_main.html",
            "documentation/index.md",
            "modelDescription.xml",
        ]
    );
    assert_eq!(files[0].1, LIBRARY);
    let xml = String::from_utf8(files[3].1.clone()).unwrap();
    assert_eq!(
        xml,
        fmu_exporter::model_description_xml::<common::Tank>().unwrap()
    );
    let html = String::from_utf8(files[1].1.clone()).unwrap();
    assert!(html.contains("<table>"), "the variable table is rendered");
    assert!(html.contains("<code>inflow</code>"));
    assert!(
        html.contains("A dh/dt = q"),
        "the model's own documentation is there"
    );
    let markdown = String::from_utf8(files[2].1.clone()).unwrap();
    assert!(
        markdown.contains("| `area` | parameter | Real | 1 | 2.0 | [0.1, inf] | Cross-section |")
    );
}

#[test]
fn same_inputs_same_bytes() {
    let make =
        || zip_bytes(&entries(&common::info(), &common::variables(), LIBRARY).unwrap()).unwrap();
    assert_eq!(make(), make());
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(make())).unwrap();
    let first = archive.by_index(0).unwrap();
    let time = first.last_modified().expect("a timestamp");
    assert_eq!((time.year(), time.month(), time.day()), (1980, 1, 1));
}

#[test]
fn resources_are_shipped_under_resources() {
    let mut info = common::info();
    info.resources = vec![
        ("paths/square.csv".into(), b"0,0\n4,0\n".to_vec()),
        ("a.txt".into(), b"a".to_vec()),
    ];
    let files = unzip(&zip_bytes(&entries(&info, &common::variables(), LIBRARY).unwrap()).unwrap());
    let names: Vec<_> = files.iter().map(|(n, _)| n.as_str()).collect();
    assert!(names.contains(&"resources/a.txt"));
    let square = files
        .iter()
        .find(|(n, _)| n == "resources/paths/square.csv")
        .unwrap();
    assert_eq!(square.1, b"0,0\n4,0\n");
}

#[test]
fn resource_paths_stay_inside_resources() {
    for bad in ["../escape.txt", "/etc/passwd", "dir\\file", ""] {
        let mut info = common::info();
        info.resources = vec![(bad.into(), Vec::new())];
        assert!(
            entries(&info, &common::variables(), LIBRARY).is_err(),
            "{bad:?}"
        );
    }
}

#[test]
fn package_writes_the_file_named_after_the_model_identifier() {
    let dir = std::env::temp_dir().join(format!("fmu-exporter-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let library = dir.join("libtank.so");
    std::fs::write(&library, LIBRARY).unwrap();
    let path = fmu_exporter::package::<common::Tank>(&library, &dir.join("out")).unwrap();
    assert_eq!(path, dir.join("out").join("Tank.fmu"));
    let files = unzip(&std::fs::read(&path).unwrap());
    assert_eq!(files[0].1, LIBRARY);
    let missing = fmu_exporter::package::<common::Tank>(&dir.join("missing.so"), &dir);
    assert!(missing.is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_documentation_with_its_own_title_keeps_it() {
    let mut info = common::info();
    info.documentation = "# The tank\n\nIts own words.";
    let text = fmu_exporter::documentation::markdown(&info, &common::variables());
    assert!(text.starts_with("# The tank\n"), "{text}");
    assert_eq!(
        text.matches("\n# ").count() + usize::from(text.starts_with("# ")),
        1
    );
    assert!(text.contains("## Variables"));
}
