//! Success of one Table 4 stack on the suite's trial seeds (master seed 1), per obstacle count and
//! setting: `cargo run --release -p manoa-core --example table4_rate -- STACK [runs]`.

#[path = "scenes/mod.rs"]
mod scenes;

use rayon::prelude::*;
use scenes::table4::table4_trial;
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let stack = args.first().cloned().unwrap_or("MANOA+-IDWA+".into());
    let runs: u64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    for n in [20usize, 40] {
        for setting in ["near", "far"] {
            let rows: Vec<String> = (0..runs)
                .into_par_iter()
                .map(|t| {
                    let seed = manoa_core::derive_seed(
                        1,
                        &["table4", &n.to_string(), setting, &t.to_string()],
                    );
                    table4_trial(&stack, n, setting, seed, false)
                        .unwrap()
                        .0
                        .status
                })
                .collect();
            let ok = rows.iter().filter(|s| *s == "reached").count();
            println!("{stack} {n} {setting}: {ok}/{runs} reached");
        }
    }
}
