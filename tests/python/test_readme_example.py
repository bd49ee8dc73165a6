"""The README's Python example runs as printed and makes its figure."""

import re

import matplotlib.image


def test_readme_example_makes_the_figure(repo, tmp_path, monkeypatch):
    readme = (repo / "README.md").read_text()
    section = readme[readme.index("## Python\n"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    assert len([line for line in code.splitlines() if line.strip()]) <= 10
    monkeypatch.chdir(tmp_path)
    exec(compile(code.replace("scenes/paper.yaml", str(repo / "scenes/paper.yaml")), "README.md", "exec"), {})
    image = matplotlib.image.imread(tmp_path / "top_tension.png")
    assert image.shape[0] > 300 and image.shape[1] > 500
    assert image[..., :3].std() > 0.05  # not a blank page: axes and a curve
