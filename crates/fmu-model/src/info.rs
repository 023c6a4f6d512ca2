//! A model's identity and what ships with it: the root attributes of modelDescription.xml,
//! the DefaultExperiment, the log categories, the documentation and the resources.

use serde::{Deserialize, Serialize};

use crate::variable::Text;

/// The model's description for modelDescription.xml and the FMU's documentation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelInfo {
    /// `modelName`, the name tools show, e.g. `"CiscreaAuv"`.
    pub model_name: Text,
    /// `modelIdentifier`: the name of the shared library and of the .fmu (a C identifier).
    pub model_identifier: Text,
    pub description: Text,
    pub author: Text,
    pub version: Text,
    pub copyright: Text,
    pub license: Text,
    /// Where the source is, if the package says (written into the documentation).
    pub repository: Text,
    pub default_experiment: DefaultExperiment,
    /// LogCategories of the model's own (name, description); the export layer adds
    /// [`crate::STANDARD_LOG_CATEGORIES`] before them.
    pub log_categories: Vec<(Text, Text)>,
    /// Whether the model reads files from `resources/` (fmi2Instantiate then requires a
    /// `file://` resource location of a folder that exists).
    pub needs_resources: bool,
    /// Files shipped in the FMU's `resources/` folder.
    pub resources: Vec<Resource>,
    /// The FMU's documentation (Markdown): equations, notes. The exporter appends the
    /// variable table.
    pub documentation: Text,
    /// For a sampled model, the Real parameter that holds its sample period T, s: the model
    /// reads its inputs and changes its outputs only at t_start + k T, so that one step from
    /// a sample instant to the next computes what any steps in between would.
    /// Written as the workspace master's vendor annotation (`fmi_schema::fmi2::Sampling`),
    /// which lets that master step the FMU every T (docs/master.md, "Member steps").
    pub sample_period_parameter: Option<Text>,
}

/// A file of the FMU's `resources/` folder: its path there (relative, `/`-separated) and
/// its contents.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Resource {
    pub path: String,
    pub contents: Vec<u8>,
}

/// DefaultExperiment (spec 2.2.5), s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: Option<f64>,
    pub step_size: f64,
}

/// What Cargo knows of the FMU's package (its Cargo.toml), read at compile time by
/// [`package!`](crate::package).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Package {
    pub name: &'static str,
    pub version: &'static str,
    /// Cargo's `authors`, separated by `:`.
    pub authors: &'static str,
    pub license: &'static str,
    pub repository: &'static str,
    pub description: &'static str,
}

impl ModelInfo {
    /// The info of a model named `model_identifier` (also its modelName) from its package:
    /// version, authors (author and copyright holder), licence, repository and description
    /// come from Cargo.toml. The DefaultExperiment is 0 to 1 s in steps of 1 ms until said
    /// otherwise.
    pub fn from_package(model_identifier: &'static str, package: Package) -> ModelInfo {
        let authors = package.authors.split(':').collect::<Vec<_>>().join(", ");
        ModelInfo {
            model_name: model_identifier.into(),
            model_identifier: model_identifier.into(),
            description: package.description.into(),
            author: authors.clone().into(),
            version: package.version.into(),
            copyright: authors.into(),
            license: package.license.into(),
            repository: package.repository.into(),
            default_experiment: DefaultExperiment::DEFAULT,
            log_categories: Vec::new(),
            needs_resources: false,
            resources: Vec::new(),
            documentation: "".into(),
            sample_period_parameter: None,
        }
    }
}

impl ModelInfo {
    /// With this documentation (Markdown: equations, notes).
    pub fn documented(mut self, documentation: &'static str) -> Self {
        self.documentation = documentation.into();
        self
    }

    /// Sampled with the period the Real parameter `name` holds
    /// ([`ModelInfo::sample_period_parameter`]).
    pub fn sampled_by(mut self, name: &'static str) -> Self {
        self.sample_period_parameter = Some(name.into());
        self
    }

    /// With a DefaultExperiment from 0 to `stop_time` s in steps of `step_size` s.
    pub fn experiment(mut self, stop_time: f64, step_size: f64) -> Self {
        self.default_experiment =
            DefaultExperiment { stop_time, step_size, ..DefaultExperiment::DEFAULT };
        self
    }
}

impl DefaultExperiment {
    /// 0 to 1 s in steps of 1 ms: a placeholder that any real model overrides.
    pub const DEFAULT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: None, step_size: 1e-3 };
}

/// The [`Package`] of the crate this is written in, from Cargo's compile-time environment.
#[macro_export]
macro_rules! package {
    () => {
        $crate::Package {
            name: env!("CARGO_PKG_NAME"),
            version: env!("CARGO_PKG_VERSION"),
            authors: env!("CARGO_PKG_AUTHORS"),
            license: env!("CARGO_PKG_LICENSE"),
            repository: env!("CARGO_PKG_REPOSITORY"),
            description: env!("CARGO_PKG_DESCRIPTION"),
        }
    };
}
