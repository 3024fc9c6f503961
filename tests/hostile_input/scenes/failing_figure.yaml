# A figure that cannot be written (its folder does not exist): the entry fails, the others stay.
- {type: b_value}
- {type: fmd_figure, file: no/such/folder/fmd.png}
- {type: d_value}
