//! celkit's integration tests, in one binary (each test binary would link
//! the whole CLI again): a module per area, each driving the built `celkit`
//! the way a user runs it, and `support` for what they share.
//!
//! Run one area with `cargo test --test tests lint_cli::`, one test by a
//! part of its name.

mod support;

mod asset_root;
mod bake_cli;
mod bake_output;
mod cache;
mod cli_flags;
mod closed_stdout;
mod config;
mod corpus;
mod depfile;
mod hermetic;
mod info;
mod input_order;
mod limits;
mod lines;
mod lint_cli;
mod lint_demo;
mod lint_real;
mod lint_samples;
mod mutation;
mod ninja;
mod output_safety;
mod output_schemas;
mod render_cli;
mod render_golden;
mod render_seams;
mod render_truth;
mod report_page;
mod report_shape;
mod report_text;
mod rules_doc;
mod samples;
mod sarif_schema;
mod texture_check;
mod texture_pack;
mod texture_samples;
mod texture_sss;
mod walking;
