# a scene with nothing in it
# name: paper
