# Scale factor applied to a link's collision geometry.
string link_name
# 1.0 = unchanged.
float64 scale
