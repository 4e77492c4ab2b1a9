hello, this is not a planning domain
