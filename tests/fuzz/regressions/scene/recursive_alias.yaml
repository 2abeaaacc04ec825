objects: &a [*a]
