# The melanin x beta_R sweep the contact-sheet examples render: its cells, their --set overrides and the sheet.
import numpy as np

import hairshade

# eumelanin concentrations (d'Eon et al. 2011: ~0 white .. 1.3 brown .. 8 black) and R highlight widths (deg)
MELANIN = [0.2, 0.6, 1.3, 3.0, 8.0]
BETA_R = [3.0, 6.0, 10.0, 14.0]


def base_scene(width, height, strands):
    """The bundled default scene's file and the --set keys that make it a contact sheet's cell, fewer strands."""
    return hairshade.default_scene_path(), {"render.width": width, "render.height": height,
                                            "hair.procedural.strands": strands}


def cells():
    """[(row, column, {--set key: value})]: rows melanin, columns beta_R."""
    out = []
    for i, melanin in enumerate(MELANIN):
        sigma_a = [round(v, 4) for v in hairshade.sigma_a_from_melanin(melanin)]
        for j, beta in enumerate(BETA_R):
            out.append((i, j, {"sigma_a": sigma_a, "beta_R_deg": beta}))
    return out


def contact_sheet(images, path, title):
    """Writes the (rows x columns) grid of uint8 images with melanin and beta_R labels (matplotlib) to `path`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    h, w = images[0][0].shape[:2]
    rows, cols = len(images), len(images[0])
    width_in, height_in = cols * w / 100 + 0.9, rows * h / 100 + 0.7  # 0.9 in for the row labels, 0.7 the title
    fig, axes = plt.subplots(rows, cols, figsize=(width_in, height_in), dpi=100, squeeze=False)
    for i in range(rows):
        for j in range(cols):
            ax = axes[i][j]
            ax.imshow(images[i][j], interpolation="nearest")
            ax.set_xticks([]), ax.set_yticks([])
            if i == 0:
                ax.set_title(f"β_R {BETA_R[j]:g}°", fontsize=9)
            if j == 0:
                ax.set_ylabel(f"melanin {MELANIN[i]:g}", fontsize=9)
    fig.suptitle(title, fontsize=9)
    fig.subplots_adjust(left=0.8 / width_in, right=0.99, bottom=0.05 / height_in, top=1 - 0.6 / height_in,
                        wspace=0.03, hspace=0.03)
    fig.savefig(path)
    plt.close(fig)


def grid(results):
    """[(row, column, image)] as a list of rows."""
    rows = 1 + max(r for r, _, _ in results)
    cols = 1 + max(c for _, c, _ in results)
    out = [[None] * cols for _ in range(rows)]
    for r, c, image in results:
        out[r][c] = image
    return out
