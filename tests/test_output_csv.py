"""heundisk.output.render writes CSV as the csv module does (its joined fast path included)."""


def test_csv_fast_path_is_csv_writer():
    # render's joined CSV is the csv module's output, and cells that need quoting still get it
    import csv
    import io

    from heundisk.output import render

    for rows in (
        [["0.1", "-1.5e-9", "2"], ["1.570796326794896", "3", "4"]],
        [["a,b", "1", "2"]],
        [['say "x"', "1", "2"]],
        [["line\nbreak", "1", "2"]],
        [["1", "2"]],
        [],
    ):
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(["x", "y", "z"])
        writer.writerows(rows)
        assert render(["x", "y", "z"], rows, "csv") == buf.getvalue()
