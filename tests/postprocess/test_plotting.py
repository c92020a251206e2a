"""The shared plotting helpers: titles fitted to the picture's width."""
from flexnet import plotting


def test_wrapped_keeps_each_line_within_its_budget_and_every_word():
    text = "Deposition and deflection: " + "the full-scale case at the defaults, three grain seeds " * 3
    out = plotting.wrapped(text, width_inch=6.0, fontsize_pt=12.0)
    budget = int(6.0 * 72.0 / (0.55 * 12.0))
    assert len(out.split("\n")) > 1
    assert all(len(line) <= budget for line in out.split("\n"))
    assert out.split() == text.split()
    assert plotting.wrapped("short", 6.0, 12.0) == "short"


def test_saved_titles_stay_inside_the_figure(tmp_path):
    # rendered: every title's box lies within the figure's width once saved
    plt = plotting.pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(6, 3))
    fig.suptitle("What flexibility does: " + "the 150 mm case, bars against the wire mesh and the RNB " * 2)
    left.set_title("P against the peak deflection of each net, flexible nets beside the rigid one")
    right.set_title("time to a stable deposit against the peak deflection, flexible and rigid")
    plotting.fit_titles(fig)
    fig.tight_layout()
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    width = fig.bbox.width
    for text in [fig._suptitle, left.title, right.title]:
        box = text.get_window_extent(renderer)
        assert box.x0 >= -1.0 and box.x1 <= width + 1.0, text.get_text()
    boxes = [ax.title.get_window_extent(renderer) for ax in (left, right)]
    assert boxes[0].x1 <= boxes[1].x0 + 1.0   # the two axes' titles do not overlap
    plt.close(fig)
