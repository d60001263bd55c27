def test_demo_writes_figures_and_summary(cli, tmp_path):
    out = tmp_path / "demo"
    r = cli("demo", "--out", out)
    assert r.returncode == 0, r.stderr
    assert str(out) in r.stdout
    assert (out / "summary.md").read_text().startswith("# manoa")
    assert len(list(out.glob("*.png"))) >= 2
    assert (out / "fusion-20-obstacles.png").exists()
    assert "The fusion" in (out / "summary.md").read_text()
