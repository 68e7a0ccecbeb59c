//! `railcontact`: the command-line face of the calculator.
//!
//! `railcontact eval [FILE|-]` reads one JSON case and prints one JSON
//! report. Bad input prints one line on stderr naming the field, the value
//! and the allowed range, nothing on stdout, and exits with status 2.

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use clap::{Parser, Subcommand};
    use plotters::prelude::{IntoDrawingArea, SVGBackend};
    use railcontact::case::{evaluate_json, parse_case};
    use railcontact::exact::ExactSolver;
    use railcontact::fastsim::FastsimSolver;
    use railcontact::plot::ellipse::Palette;
    use railcontact::plot::slipmap::draw_slip_map;
    use railcontact::sweep::{saturation_curves, SweepDirection, SweepSpec};
    use std::io::Read;
    use std::process::ExitCode;

    const EXAMPLES: &str = "Examples:
  railcontact eval case.json
  echo '{\"normal_load\": 1e5, \"contact\": {\"semi_axes\": {\"a\": 0.006, \"b\": 0.006}},
         \"creepage\": {\"longitudinal\": 0.001}}' | railcontact eval -
  railcontact sweep case.json --direction lateral --to 0.01 --points 100 > curves.csv
  railcontact sweep case.json --direction combined --from -5 --to 5
  railcontact map case.json > map.csv
  railcontact map case.json --format svg > map.svg
  railcontact map case.json --model exact --format svg > exact.svg";

    /// Wheel-rail rolling contact: Hertz, Kalker's coefficients and creep forces.
    #[derive(Parser)]
    #[command(name = "railcontact", version, after_help = EXAMPLES)]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand)]
    enum Command {
        /// Evaluate one JSON case (SI units) and print the JSON report.
        Eval {
            /// The case file, or `-` (the default) for standard input.
            #[arg(default_value = "-")]
            file: String,
        },
        /// Write saturation curves F/(mu N) of every model as CSV, one column per model.
        Sweep {
            /// The case file, or `-` (the default) for standard input.
            #[arg(default_value = "-")]
            file: String,
            /// The swept creepage: longitudinal, lateral, spin [rad/m], or combined (a
            /// factor on the case's creepage).
            #[arg(long, default_value = "longitudinal")]
            direction: Direction,
            /// First value of the swept quantity.
            #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
            from: f64,
            /// Last value (default: 0.01 for xi and eta, 5 rad/m for spin, 10 for combined).
            #[arg(long, allow_negative_numbers = true)]
            to: Option<f64>,
            /// Number of points, 2..=2000.
            #[arg(long, default_value_t = 100)]
            points: usize,
        },
        /// Write the FASTSIM map of the contact patch (grid from the case's `fastsim`):
        /// CSV with one line per element, or an SVG picture.
        Map {
            /// The case file, or `-` (the default) for standard input.
            #[arg(default_value = "-")]
            file: String,
            /// Output format.
            #[arg(long, default_value = "csv")]
            format: MapFormat,
            /// The model: FASTSIM, or Kalker's exact theory (grid from the case's `exact`,
            /// default n = 40).
            #[arg(long, default_value = "fastsim")]
            model: MapModel,
        },
    }

    fn map(text: &str, format: MapFormat, model: MapModel) -> Result<String, String> {
        let p = parse_case(text)
            .and_then(|case| case.resolve())
            .map_err(|e| e.to_string())?;
        let mut fastsim = FastsimSolver::new();
        let mut exact = ExactSolver::new();
        let view = match model {
            MapModel::Fastsim => {
                fastsim
                    .solve(p.contact(), p.creepage(), p.fastsim())
                    .map_err(|e| e.to_string())?;
                fastsim.map()
            }
            MapModel::Exact => {
                exact
                    .solve(p.contact(), p.creepage(), &p.exact_or_default())
                    .map_err(|e| e.to_string())?;
                exact.map()
            }
        };
        match format {
            MapFormat::Csv => Ok(view.to_csv()),
            MapFormat::Svg => {
                let mut svg = String::new();
                {
                    let root = SVGBackend::with_string(&mut svg, (720, 540)).into_drawing_area();
                    draw_slip_map(&root, view, &Palette::LIGHT)
                        .map_err(|e| format!("map: drawing failed: {e}"))?;
                    root.present()
                        .map_err(|e| format!("map: drawing failed: {e}"))?;
                }
                Ok(svg + "\n")
            }
        }
    }

    #[derive(Clone, Copy, clap::ValueEnum)]
    enum MapModel {
        Fastsim,
        Exact,
    }

    #[derive(Clone, Copy, clap::ValueEnum)]
    enum MapFormat {
        Csv,
        Svg,
    }

    #[derive(Clone, Copy, clap::ValueEnum)]
    enum Direction {
        Longitudinal,
        Lateral,
        Spin,
        Combined,
    }

    impl From<Direction> for SweepDirection {
        fn from(d: Direction) -> Self {
            match d {
                Direction::Longitudinal => SweepDirection::Longitudinal,
                Direction::Lateral => SweepDirection::Lateral,
                Direction::Spin => SweepDirection::Spin,
                Direction::Combined => SweepDirection::Combined,
            }
        }
    }

    fn sweep(
        text: &str,
        direction: Direction,
        from: f64,
        to: Option<f64>,
        points: usize,
    ) -> Result<String, String> {
        let case = parse_case(text).map_err(|e| e.to_string())?;
        let direction = SweepDirection::from(direction);
        let to = to.unwrap_or(match direction {
            SweepDirection::Longitudinal | SweepDirection::Lateral => 0.01,
            SweepDirection::Spin => 5.0,
            SweepDirection::Combined => 10.0,
        });
        let spec = SweepSpec {
            direction,
            from,
            to,
            points,
        };
        saturation_curves(&case, &spec)
            .map(|c| c.to_csv())
            .map_err(|e| e.to_string())
    }

    fn read_input(file: &str) -> Result<String, String> {
        let mut text = String::new();
        if file == "-" {
            std::io::stdin()
                .read_to_string(&mut text)
                .map_err(|e| format!("input: cannot read standard input: {e}"))?;
        } else {
            text = std::fs::read_to_string(file)
                .map_err(|e| format!("input: cannot read {file}: {e}"))?;
        }
        Ok(text)
    }

    pub fn main() -> ExitCode {
        let cli = Cli::parse();
        let out = match cli.command {
            Command::Eval { file } => read_input(&file)
                .and_then(|text| evaluate_json(&text).map_err(|e| e.to_string()))
                .map(|json| json + "\n"),
            Command::Sweep {
                file,
                direction,
                from,
                to,
                points,
            } => read_input(&file).and_then(|text| sweep(&text, direction, from, to, points)),
            Command::Map {
                file,
                format,
                model,
            } => read_input(&file).and_then(|text| map(&text, format, model)),
        };
        match out {
            Ok(text) => {
                print!("{text}");
                ExitCode::SUCCESS
            }
            Err(msg) => {
                eprintln!("error: {}", msg.replace('\n', " "));
                ExitCode::from(2)
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
