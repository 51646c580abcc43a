//! The one presets registry: every document shipped under `scenarios/`, compiled in, by kind and
//! name. Each kind's list is what its CLI command and wasm export offer; [`find`] looks a name up
//! in all of them.

/// The scenario presets (single pair), by name.
pub const PRESETS: &[(&str, &str)] = &[("table1", include_str!("../../scenarios/table1.json"))];

/// The gearbox presets, by name.
pub const GEARBOX_PRESETS: &[(&str, &str)] = &[
    (
        "table2-gearbox",
        include_str!("../../scenarios/table2-gearbox.json"),
    ),
    (
        "table2-paper-optimum",
        include_str!("../../scenarios/table2-paper-optimum.json"),
    ),
];

/// The sweep presets (paper section 3), by name.
pub const SWEEP_PRESETS: &[(&str, &str)] = &[
    (
        "sweep-backlash",
        include_str!("../../scenarios/sweep-backlash.json"),
    ),
    (
        "sweep-mass",
        include_str!("../../scenarios/sweep-mass.json"),
    ),
    (
        "sweep-amplitude",
        include_str!("../../scenarios/sweep-amplitude.json"),
    ),
];

/// The continuation presets (`rattlelab continue`), by name.
pub const CONTINUATION_PRESETS: &[(&str, &str)] = &[
    (
        "continue-bouncing-ball",
        include_str!("../../scenarios/continue-bouncing-ball.json"),
    ),
    (
        "continue-backlash",
        include_str!("../../scenarios/continue-backlash.json"),
    ),
];

/// The optimisation presets, by name.
pub const OPTIMIZE_PRESETS: &[(&str, &str)] = &[(
    "optimize-table2",
    include_str!("../../scenarios/optimize-table2.json"),
)];

/// The basins-of-attraction presets, by name.
pub const BASINS_PRESETS: &[(&str, &str)] = &[(
    "basins-bouncing-ball",
    include_str!("../../scenarios/basins-bouncing-ball.json"),
)];

/// The run-up presets (`rattlelab runup`), by name.
pub const RUNUP_PRESETS: &[(&str, &str)] = &[(
    "runup-table2",
    include_str!("../../scenarios/runup-table2.json"),
)];

/// The scenario document of a scenario preset by name (`table1`, ...), or `None`.
pub fn preset(name: &str) -> Option<&'static str> {
    lookup(PRESETS, name)
}

/// The document of a preset of one kind (`list` is one of the lists above) by name, or `None`.
pub fn lookup(list: &[(&str, &'static str)], name: &str) -> Option<&'static str> {
    list.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// The document of a shipped preset of any kind by name, or `None`.
pub fn find(name: &str) -> Option<&'static str> {
    [
        PRESETS,
        GEARBOX_PRESETS,
        SWEEP_PRESETS,
        OPTIMIZE_PRESETS,
        BASINS_PRESETS,
        CONTINUATION_PRESETS,
        RUNUP_PRESETS,
    ]
    .into_iter()
    .find_map(|list| lookup(list, name))
}

/// The names of the presets in `list`, in order.
pub fn names(list: &[(&'static str, &str)]) -> Vec<&'static str> {
    list.iter().map(|(n, _)| *n).collect()
}
