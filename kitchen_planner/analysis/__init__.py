"""Stage 1, recipe analysis (the paper's Fig. 1, upper half), in pipeline order:

reader -> textnorm -> morphology -> vocabulary -> extraction -> sequencing -> pipeline -> document, batch.
"""
