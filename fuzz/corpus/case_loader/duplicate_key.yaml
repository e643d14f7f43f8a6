name: a
name: b
