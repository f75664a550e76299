"""The campaigns that make granseg/data/, as data: each module holds one campaign's scenes (a
base scene and its variations, granseg.dsmc.campaign.vary), and for a campaign with one run
per row the row of one run, the table's columns and its Campaign. The tools in tools/ are
their command lines; the combined campaigns' analyses (fits across runs, the conductivity's
parts) are the row builders of their tools.

    homogeneous   paper_points (fig n2, mu2, mu15), disk_points (d = 2)
    slab          slab_fig2 (fig2, and its gravity series), enskog_fig3 (fig3),
                  slab_checks (the slab's checks 3, 5, 6)
    combined      slab_diffusion, enskog_diffusion (D*, D^T* from Lambda(g*) and D0*),
                  enskog_fourier (the Enskog slab's conductivity, variant by variant)
    cost          cost_ladder (the scenes of ``granseg cost``; no stored data)

Figures read the stored data (granseg.dsmc.campaign.load_points, or the CSVs) and take the
scenes of their live "fast" budget from here.
"""
