"""The homogeneous wing: a periodic box of the heated (or freely cooling) Enskog gas with
intruders (gamma, zeta*, a2, D0*). Modules: spec (operators), layout (slots), setup
(constants, initial state), run (the block loop), analysis (Result), timeseries (files)."""
