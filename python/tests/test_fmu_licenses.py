"""The licence file of every FMU the project builds (issue 19, item 4): one
`documentation/licenses/license.txt` (FMI 3.0 §2.5.1.1 entry point) per archive instead of one
file per crate and text; it lists the crates linked into that FMU's binary with their licence
texts, each distinct text once."""

import re
import zipfile

import pytest

from conftest import TARGET

ENTRY = "documentation/licenses/license.txt"
ARCHIVES = {
    "fmu/OmegaCable.fmu": "binaries/linux64/OmegaCable.so",
    "fmu/OmegaEnvironment.fmu": "binaries/linux64/OmegaEnvironment.so",
    "fmu/fmi3/OmegaCable.fmu": "binaries/x86_64-linux/OmegaCable.so",
    "fmu/fmi3/OmegaEnvironment.fmu": "binaries/x86_64-linux/OmegaEnvironment.so",
}


@pytest.mark.parametrize("archive,binary", sorted(ARCHIVES.items()))
def test_one_licence_file_per_fmu_with_each_text_once(archive, binary):
    path = TARGET / archive
    if not path.exists():
        pytest.fail(f"{path} not found: run `cargo run --release -p fmu-build` first")
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        text = z.read(ENTRY).decode("utf-8")
    assert [n for n in names if n.startswith("documentation/licenses/")] == [ENTRY]
    assert len(names) <= 5, names
    assert binary in names
    assert text.startswith(f"Licences of {binary}\n")
    stated = re.search(r"^(\d+) crates, (\d+) distinct licence texts\.$", text, re.M)
    assert stated, text[:600]
    n_crates, n_texts = int(stated[1]), int(stated[2])
    crates = re.findall(r"^(\S+) (\d\S*)\n  licence:    (.+)$", text, re.M)
    assert len(crates) == n_crates
    names_linked = {c[0] for c in crates}
    # the physics stack is linked; the command line's crates and proc-macros are not
    assert {"omega-cable", "nalgebra", "clarabel", "serde"} <= names_linked
    assert not names_linked & {"clap", "plotters", "serde_derive", "image"}
    assert all(c[2].strip() for c in crates)
    # each distinct text once: the bodies between the "-------- [n]" headers differ
    parts = re.split(r"^-------- \[(\d+)\] .* -- used by: (.*)$", text, flags=re.M)
    numbers, users, bodies = parts[1::3], parts[2::3], parts[3::3]
    assert [int(n) for n in numbers] == list(range(1, n_texts + 1))
    stripped = [b.strip() for b in bodies]
    assert len(set(stripped)) == len(stripped) == n_texts
    assert all(stripped)
    # every crate that lists texts points at existing numbers, and the text names it back
    for name, version, _ in crates:
        block = re.search(rf"^{re.escape(name)} {re.escape(version)}\n(?:  .*\n)*?  texts:      (.*)$",
                          text, re.M)
        assert block, name
        for n in re.findall(r"\[(\d+)\]", block[1]):
            assert f"{name} {version}" in users[int(n) - 1].split(", "), (name, n)
