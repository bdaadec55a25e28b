# Planar ("true 2-D") collapse of columns of aluminium rods: the experimental power laws.
#
# Source: C. T. Nguyen, H. H. Bui and R. Fukagawa (2015), "Failure mechanism of true 2D granular
#   flows", arXiv:1512.05180; the numbers below are those of its abstract, read on the stored
#   pages https://koineu.com/en/posts/2015/12/2015-12-17-1512_05180 and
#   https://preview.concepedia.online/publication/W1550216434 (the paper's body and figures were
#   not available).  The same group and the same granular material (stacked aluminium rods) as the
#   Bui, Fukagawa, Sako & Ohno (2008) collapse experiment of the soil issue.
# Notation (the abstract's): a = h0/d0, the initial height over the initial width of the column;
#   d_inf the maximum run-out distance, measured from the back wall like d0; h_inf the final height.
# Caveats: the abstract says the bed (hard or soft) changes the final run-out, and does not say
#   which bed the laws are for; it gives no scatter.  For a <= 0.65 it gives no run-out law, only
#   h_inf = h0.
low_a:
  a_max: 0.65
  height_ratio: 1.0          # h_inf / h0
laws:                        # value = prefactor * a ** exponent, for a_min <= a <= a_max (null: open)
  runout_excess:             # (d_inf - d0) / d0
    - {prefactor: 3.25, exponent: 0.96, a_min: 0.65, a_max: 1.5}
    - {prefactor: 3.80, exponent: 0.73, a_min: 1.5, a_max: null}
  runout_ratio:              # d_inf / d0
    - {prefactor: 4.30, exponent: 0.72, a_min: 0.65, a_max: null}
  height_ratio:              # h0 / h_inf; the abstract's exponent is 2/3
    - {prefactor: 1.42, exponent: 0.6666666666666666, a_min: 0.65, a_max: null}
