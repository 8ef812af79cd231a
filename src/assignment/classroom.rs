//! The GitHub Classroom workflow a hand-out carries (`.github/workflows/classroom.yml`): one
//! graded step per function to write, which runs the tests that fail while it is a stub (its
//! chapter's `regions.toml`), worth one point, and Classroom's reporter over them all.

use std::fmt::Write as _;

use super::handout::Handout;

/// Where the workflow goes, relative to the hand-out's root.
pub const WORKFLOW: &str = ".github/workflows/classroom.yml";

/// How many minutes one graded step may take, its build included.
const STEP_MINUTES: u32 = 15;

/// The workflow's text for `handout`.
#[must_use]
pub fn workflow(handout: &Handout) -> String {
    let mut steps = String::new();
    let mut runners = Vec::new();
    for (i, region) in handout.regions.iter().enumerate() {
        let id = format!("region-{}", i + 1);
        let tests = if region.tests.is_empty() {
            // No kept list: the chapter's every test.
            String::new()
        } else {
            format!(" -- --exact {}", region.tests.join(" "))
        };
        let _ = write!(
            steps,
            "    - name: {function}\n      id: {id}\n      uses: \
             classroom-resources/autograding-command-grader@v1\n      with:\n        \
             test-name: '{function} ({file})'\n        setup-command: ''\n        command: \
             'cargo test --locked --no-fail-fast -p {package}{tests}'\n        timeout: \
             {STEP_MINUTES}\n        max-score: 1\n",
            function = region.function,
            file = region.file,
            package = region.package,
        );
        runners.push(id);
    }
    let results: String = runners
        .iter()
        .map(|id| {
            format!(
                "        {}_RESULTS: \"${{{{steps.{id}.outputs.result}}}}\"\n",
                id.to_uppercase()
            )
        })
        .collect();
    format!(
        "# Written by `drt assignment`: one point per function to write, for the tests that fail \
         while it is a stub.\nname: Autograding Tests\n'on':\n- push\n- repository_dispatch\n\
         permissions:\n  checks: write\n  actions: read\n  contents: read\njobs:\n  \
         run-autograding-tests:\n    runs-on: ubuntu-latest\n    if: github.actor != \
         'github-classroom[bot]'\n    steps:\n    - name: Checkout code\n      uses: \
         actions/checkout@v4\n{steps}    - name: Autograding Reporter\n      uses: \
         classroom-resources/autograding-grading-reporter@v1\n      env:\n{results}      \
         with:\n        runners: {}\n",
        runners.join(",")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assignment::handout::HandoutRegion;

    fn region(function: &str, tests: &[&str]) -> HandoutRegion {
        HandoutRegion {
            package: "ch02-sampling".into(),
            function: function.into(),
            file: "chapters/02-sampling/src/shapes/disc/polar.rs".into(),
            line: 18,
            stub: "todo!(\"…\")".into(),
            tests: tests.iter().map(|t| (*t).to_owned()).collect(),
        }
    }

    #[test]
    fn each_function_is_a_graded_step_running_its_own_tests_and_the_reporter_names_them_all() {
        let handout = Handout {
            stubbed: vec!["02".into()],
            regions: vec![
                region("sample_uniform_disk_polar", &["a::one", "b::two"]),
                region("uniform_disk_pdf", &[]),
            ],
        };
        let text = workflow(&handout);
        assert!(
            text.contains(
                "        command: 'cargo test --locked --no-fail-fast -p ch02-sampling -- --exact \
                 a::one b::two'\n"
            ),
            "{text}"
        );
        // A region without kept tests is graded on the chapter's every test.
        assert!(
            text.contains(
                "        command: 'cargo test --locked --no-fail-fast -p ch02-sampling'\n"
            ),
            "{text}"
        );
        assert!(
            text.contains("        REGION-2_RESULTS: \"${{steps.region-2.outputs.result}}\"\n")
        );
        assert!(
            text.contains("        runners: region-1,region-2\n"),
            "{text}"
        );
        assert_eq!(text.matches("        max-score: 1\n").count(), 2, "{text}");
    }
}
