"""The small-amplitude optimal cost J*(chi)/J*(0) on the full model, against the closed forms and
the paper's Table 2."""

import numpy as np
from _common import out_path

from oddswim import cost, plot

print("fixed +x, from rest on closed gaits:", np.round(cost.table2(2.0, 1.0, 4.0, [0.3, 0.6, 1.0]), 3))
# The turn's cubic forms at rtol 1e-10: tau to 1e-12 relative, in 40% of the default's time.
turn_chis = (0.0, 0.5, 1.0)
turns = {steady: np.concatenate([[1.0], cost.turn_table(2.0, 1.0, 4.0, turn_chis[1:], steady=steady,
                                                        rtol=1e-10, atol=1e-10)])
         for steady in (True, False)}
fig = plot.cost_figure(chis=np.linspace(-1, 1, 11), turn_chis=turn_chis, turn_ratios=turns)
fig.savefig(out_path("cost_curves.png"), dpi=120)
