name: a
