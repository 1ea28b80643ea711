#pragma once
// The distribution functions the other stats headers need, written here so that the module depends
// on core only: the standard normal CDF and quantile, Student's t CDF and quantile (through the
// regularized incomplete beta function) and the binomial CDF. Accuracy: close to double precision
// (the tests compare against tabulated values).
namespace inpipe::stats {

// z of a two-sided 95 % normal interval (the 0.975 quantile of the standard normal).
constexpr double kZ95 = 1.959963984540054;

double normal_pdf(double x);
double normal_cdf(double x);  // Phi(x), accurate in both tails (through erfc)
// Phi^-1(p) for 0 < p < 1; -inf at 0, +inf at 1; std::invalid_argument outside [0, 1] or NaN.
double normal_quantile(double p);

// I_x(a, b), a, b > 0, 0 <= x <= 1.
double regularized_incomplete_beta(double a, double b, double x);
// P(T <= t) for Student's t with dof > 0 degrees of freedom.
double student_t_cdf(double t, double dof);
// The p quantile of Student's t, 0 < p < 1, dof > 0.
double student_t_quantile(double p, double dof);

// P(X <= k) for X ~ Binomial(n, q), exact summation in log space; 0 for k < 0, 1 for k >= n.
double binomial_cdf(int k, int n, double q);

}  // namespace inpipe::stats
