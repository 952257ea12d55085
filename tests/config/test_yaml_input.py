"""Input YAML: hostile files are refused quickly, in one line naming the file and the line."""

import pytest

from stepover_cli.config.yaml_input import MAX_INPUT_BYTES, read_yaml
from stepover_cli.errors import InputError


def write(tmp_path, content) -> str:
    path = tmp_path / "input.yaml"
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    return path


def alias_bomb(levels: int = 9) -> str:
    """Each level refers nine times to the previous one: 9**levels strings if expanded."""
    lines = ["l0: &l0 [x, x, x, x, x, x, x, x, x]"]
    for i in range(1, levels + 1):
        lines.append(f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("content, words", [
    ("a: 1\nb: 2\na: 3\n", "'a' again (line 3)"),
    ("a: &x [1, 2]\nb: *x\n", "without aliases (*name) (line 2)"),
    (b"height: \xff\n", "UTF-8 text"),
    ("a: [\n", "valid YAML (line 2)"),
    ("- 1\n- 2\n", "a mapping at the top level"),
])
def test_refused_with_the_reason(tmp_path, content, words):
    path = write(tmp_path, content)
    with pytest.raises(InputError) as caught:
        read_yaml(path)
    message = str(caught.value)
    assert message.startswith(str(path)) and words in message and "\n" not in message


def test_an_alias_bomb_is_refused_at_its_first_alias(tmp_path):
    with pytest.raises(InputError, match=r"aliases \(\*name\) \(line 2\)"):
        read_yaml(write(tmp_path, alias_bomb()))


def test_a_file_larger_than_the_bound_is_not_parsed(tmp_path):
    path = write(tmp_path, "a: [" + "1, " * (MAX_INPUT_BYTES // 3) + "1]\n")
    with pytest.raises(InputError, match="at most"):
        read_yaml(path)


def test_numbers_with_an_exponent_are_numbers(tmp_path):
    data = read_yaml(write(tmp_path, "a: 1e-9\nb: 2.5E3\nc: -1e+5\nd: '1e-9'\ne: 0.15\n"))
    assert data == {"a": 1e-9, "b": 2500.0, "c": -1e5, "d": "1e-9", "e": 0.15}
