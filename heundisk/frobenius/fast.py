def evaluate_float64(*a, **k):
    raise NotImplementedError
