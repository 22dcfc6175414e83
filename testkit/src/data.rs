//! Loaders for the reference set in `tests/data/` (format in its README).

use graspspan::{Contact, Grasp, Vec3};

/// Directory of the reference set.
pub fn data_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data")
}

/// One labelled reference grasp. Labels: 1 yes, 0 no, 2 band.
#[derive(Clone, Debug)]
pub struct Labeled {
    /// Line number in grasps.txt (1-based).
    pub line: usize,
    /// The grasp.
    pub grasp: Grasp,
    /// Family name (first column of labels.txt).
    pub family: String,
    /// Force label.
    pub force: u8,
    /// Torque labels about each contact.
    pub torques: [u8; 4],
    /// Force-closure label.
    pub closure: u8,
}

impl Labeled {
    /// The five filter labels: force, t0..t3.
    pub fn filter_labels(&self) -> [u8; 5] {
        [
            self.force,
            self.torques[0],
            self.torques[1],
            self.torques[2],
            self.torques[3],
        ]
    }
}

/// Parses one grasp line of 28 numbers (NaN/inf spelled as Rust parses them).
pub fn parse_grasp(line: &str) -> Grasp {
    let v: Vec<f32> = line
        .split_whitespace()
        .map(|t| {
            t.parse::<f32>()
                .unwrap_or_else(|e| panic!("bad number {t:?}: {e}"))
        })
        .collect();
    let numbers: [f32; 28] = v
        .try_into()
        .unwrap_or_else(|v: Vec<f32>| panic!("expected 28 numbers, got {}: {line}", v.len()));
    grasp_of(&numbers)
}

/// The grasp of 28 numbers: each contact's seven [`fields`] in turn.
pub fn grasp_of(v: &[f32; 28]) -> Grasp {
    let c = |i: usize| {
        let b = 7 * i;
        Contact::new(
            Vec3::new(v[b], v[b + 1], v[b + 2]),
            Vec3::new(v[b + 3], v[b + 4], v[b + 5]),
            v[b + 6],
        )
    };
    Grasp::new([c(0), c(1), c(2), c(3)])
}

/// The grasp of 28 f32 bit patterns written as hexadecimal words separated
/// by white space (`3f800000 80000000 …`), in the order of [`grasp_of`].
pub fn grasp_of_hex(words: &str) -> Grasp {
    let v: Vec<f32> = words
        .split_whitespace()
        .map(|w| {
            let bits = u32::from_str_radix(w, 16)
                .unwrap_or_else(|e| panic!("bad hexadecimal word {w:?}: {e}"));
            f32::from_bits(bits)
        })
        .collect();
    let numbers: [f32; 28] = v
        .try_into()
        .unwrap_or_else(|v: Vec<f32>| panic!("expected 28 words, got {}: {words}", v.len()));
    grasp_of(&numbers)
}

fn read(name: &str) -> String {
    let p = data_dir().join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Every grasp of grasps.txt.
pub fn load_grasps() -> Vec<Grasp> {
    read("grasps.txt")
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(parse_grasp)
        .collect()
}

/// Every grasp of bad.txt.
pub fn load_bad() -> Vec<Grasp> {
    read("bad.txt")
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(parse_grasp)
        .collect()
}

fn label(t: &str) -> u8 {
    match t {
        "0" => 0,
        "1" => 1,
        "2" => 2,
        _ => panic!("bad label {t:?}"),
    }
}

/// grasps.txt joined with labels.txt.
pub fn load_reference() -> Vec<Labeled> {
    let grasps = load_grasps();
    let labels: Vec<String> = read("labels.txt")
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(String::from)
        .collect();
    assert_eq!(
        grasps.len(),
        labels.len(),
        "grasps.txt and labels.txt differ in length"
    );
    grasps
        .into_iter()
        .zip(labels)
        .enumerate()
        .map(|(i, (grasp, l))| {
            let t: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(t.len(), 7, "labels line {}: {l}", i + 1);
            Labeled {
                line: i + 1,
                grasp,
                family: t[0].to_string(),
                force: label(t[1]),
                torques: [label(t[2]), label(t[3]), label(t[4]), label(t[5])],
                closure: label(t[6]),
            }
        })
        .collect()
}

/// A contact's seven numbers: position, normal, friction.
pub fn fields(c: &Contact) -> [f32; 7] {
    let (p, n) = (c.position, c.normal);
    [p.x, p.y, p.z, n.x, n.y, n.z, c.mu]
}

/// The five answers of a filter report in question order: forces, then
/// torques about p0..p3.
pub fn answers<T: Copy>(forces: T, torques: [T; 4]) -> [T; 5] {
    let [t0, t1, t2, t3] = torques;
    [forces, t0, t1, t2, t3]
}

/// A grasp printed so it can be pasted back into a test: every f32 as its
/// `{:?}` value and its bit pattern.
pub fn describe(g: &Grasp) -> String {
    let mut s = String::new();
    for c in &g.contacts {
        let vals = fields(c);
        s.push_str(&format!(
            "  {:?} bits {:?}\n",
            vals,
            vals.map(f32::to_bits).map(|b| format!("{b:#010x}"))
        ));
    }
    s
}
