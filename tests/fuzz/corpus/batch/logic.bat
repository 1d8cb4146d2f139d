p := TRUE && FALSE || !FALSE
q := TRUE and FALSE or not TRUE
print(p, q)
